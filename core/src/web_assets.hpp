#pragma once
// The dashboard's page and its assets (core/web, and Chart.js from Debian's libjs-chart.js),
// built into the program by core/web/embed_assets.cmake: the live view works on a cell network
// without internet, and no request reaches the file system.
#include <cstddef>
#include <span>
#include <string_view>

namespace mint::core {

struct WebAsset {
  std::string_view path;          // "/app.js"
  std::string_view content_type;  // "text/javascript; charset=utf-8"
  const unsigned char* data;
  std::size_t size;
};

std::span<const WebAsset> web_assets() noexcept;

}  // namespace mint::core
