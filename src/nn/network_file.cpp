#include "dancepro/nn/network_file.hpp"

#include <torch/torch.h>

#include "dancepro/io/error.hpp"
#include "dancepro/nn/model_file.hpp"

namespace dancepro::nn {
namespace {

template <class Config>
std::map<std::string, std::string> metadata_for(const char* kind, Config config,
                                                io::ConfigSchema (*schema_of)(Config&)) {
  return {{kNetworkKey, kind},
          {kConfigKey, io::dump_config(schema_of(config), /*with_comments=*/false)},
          {kVersionKey, DANCEPRO_VERSION}};
}

// Reads the stored config of a `kind` network into `config`.
template <class Config>
void read_config(const std::filesystem::path& path, const char* kind, Config& config,
                 io::ConfigSchema (*schema_of)(Config&)) {
  const auto metadata = read_model_metadata(path);
  const auto network = metadata.find(kNetworkKey);
  if (network == metadata.end() || network->second != kind)
    throw Error(path.string(), std::string("not a dancepro ") + kind + " network file (" +
                                   kNetworkKey + " = '" +
                                   (network == metadata.end() ? "" : network->second) + "')");
  const auto text = metadata.find(kConfigKey);
  if (text == metadata.end()) throw Error(path.string(), "the file stores no config");
  io::apply_config_text(schema_of(config), text->second, path.string());
}

template <class Loaded, class Net>
Loaded load_network(const std::filesystem::path& path, c10::Device device, const char* kind,
                    io::ConfigSchema (*schema_of)(decltype(Loaded::config)&)) {
  Loaded loaded;
  read_config(path, kind, loaded.config, schema_of);
  loaded.net = Net(loaded.config);
  loaded.net->to(device);
  load_module(*loaded.net, path);
  loaded.net->eval();
  return loaded;
}

}  // namespace

void save_align_net(const AlignNet& net, const AlignNetConfig& config,
                    const std::filesystem::path& path) {
  save_module(*net, path, metadata_for("align", config, &align_net_schema));
}

void save_enhance_net(const EnhanceNet& net, const EnhanceNetConfig& config,
                      const std::filesystem::path& path) {
  save_module(*net, path, metadata_for("enhance", config, &enhance_net_schema));
}

LoadedAlignNet load_align_net(const std::filesystem::path& path, c10::Device device) {
  return load_network<LoadedAlignNet, AlignNet>(path, device, "align", &align_net_schema);
}

LoadedEnhanceNet load_enhance_net(const std::filesystem::path& path, c10::Device device) {
  return load_network<LoadedEnhanceNet, EnhanceNet>(path, device, "enhance", &enhance_net_schema);
}

}  // namespace dancepro::nn
