#pragma once
// Writing `mato view` pages: the page and its data next to the scripts it loads with plain
// <script> tags (no modules, no fetch), so it opens offline from a file:// URL.
//   <dir>/<stem>.html, <dir>/<stem>.data.js (window.MATO_VIEW = {mato.view JSON})
//   <dir>/three.min.js, OrbitControls.js (Debian's libjs-three, copied at build time),
//   <dir>/viewer.js, viewer.css (services/cli/web)
// Several pages may share one directory and its scripts (the report's view/ folder).
#include <string>

#include <nlohmann/json.hpp>

namespace mato::cli {

// The scripts beside the installed binary (<prefix>/share/mato/web), else the build tree's copy.
std::string default_web_dir();

// Copies the scripts of `web_dir` into `dir` (created). Throws mato::Error naming a missing one.
void write_view_assets(const std::string& web_dir, const std::string& dir);

// Writes <dir>/<stem>.html and <dir>/<stem>.data.js; returns the page's path.
std::string write_view_page(const std::string& dir, const std::string& stem,
                            const nlohmann::json& view);

}  // namespace mato::cli
