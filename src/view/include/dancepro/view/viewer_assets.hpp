// The files of the `view` page (web/viewer/: viewer.html, viewer.css and the scripts), embedded
// into the library when it is built (cmake/EmbedFiles.cmake): the page's code lives and is
// tested as real files, and the tool needs nothing beside its binary to write a page.
#pragma once

#include <span>
#include <string_view>

namespace dancepro::view {

struct EmbeddedFile {
  std::string_view name;     // the file's name in web/viewer/ ("viewer.js")
  std::string_view content;  // its bytes
};

// Every embedded file, in the build's order (the generated src/view/viewer_assets.cpp).
std::span<const EmbeddedFile> viewer_assets();

// The content of the file called `name`; throws std::out_of_range if the build has none.
std::string_view viewer_asset(std::string_view name);

}  // namespace dancepro::view
