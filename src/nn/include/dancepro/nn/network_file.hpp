// Saving and loading the two networks with the config that built them: the file's metadata
// holds the network kind and the resolved `model.` config, so loading rebuilds the network
// before filling in its weights.
#pragma once

#include <filesystem>

#include <c10/core/Device.h>

#include "dancepro/nn/align_net.hpp"
#include "dancepro/nn/enhance_net.hpp"
#include "dancepro/nn/network_config.hpp"

namespace dancepro::nn {

struct LoadedAlignNet {
  AlignNetConfig config;
  AlignNet net{nullptr};
};
struct LoadedEnhanceNet {
  EnhanceNetConfig config;
  EnhanceNet net{nullptr};
};

void save_align_net(const AlignNet& net, const AlignNetConfig& config,
                    const std::filesystem::path& path);
void save_enhance_net(const EnhanceNet& net, const EnhanceNetConfig& config,
                      const std::filesystem::path& path);

// Throws dancepro::Error when the file holds the other kind of network, no config, or weights
// that do not fit the stored config. The network comes back on `device`, in eval mode.
LoadedAlignNet load_align_net(const std::filesystem::path& path, c10::Device device);
LoadedEnhanceNet load_enhance_net(const std::filesystem::path& path, c10::Device device);

}  // namespace dancepro::nn
