#include "dancepro/view/viewer_assets.hpp"

#include <stdexcept>
#include <string>

namespace dancepro::view {

std::string_view viewer_asset(std::string_view name) {
  for (const EmbeddedFile& file : viewer_assets())
    if (file.name == name) return file.content;
  throw std::out_of_range("viewer_asset: the build embeds no file " + std::string(name));
}

}  // namespace dancepro::view
