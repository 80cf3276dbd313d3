#include "view_page.hpp"

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "mato/core/error.hpp"
#include "report_page.hpp"

namespace mato::cli {
namespace {

namespace fs = std::filesystem;

constexpr const char* kAssets[] = {"three.min.js", "OrbitControls.js", "viewer.js", "viewer.css"};

void write_file(const fs::path& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
  ensure(out.good(), "mato view: cannot write '{}'", path.string());
}

// Errors are caught before any script runs, so a script that fails to load or throws, and
// console.error (three.js reports shader and WebGL failures there), show on the page and in
// #status, which the browser test reads, rather than as a blank canvas.
constexpr const char* kErrorCatcher = R"(<script>
window.matoErrors = [];
function matoReportError(text) {
  window.matoErrors.push(text);
  var s = document.getElementById('status');
  if (s) { s.setAttribute('data-state', 'error'); s.textContent = 'error: ' + window.matoErrors.join('; '); }
}
window.addEventListener('error', function (e) {
  var t = e.target;
  if (t && t !== window && (t.src || t.href)) matoReportError('cannot load ' + (t.src || t.href));
  else matoReportError(e.message + (e.filename ? ' (' + e.filename.split('/').pop() + ':' + e.lineno + ')' : ''));
}, true);
var matoConsoleError = console.error;
console.error = function () {
  matoReportError(Array.prototype.join.call(arguments, ' '));
  matoConsoleError.apply(console, arguments);
};
</script>
)";

}  // namespace

std::string default_web_dir() {
  std::error_code error;
  const fs::path exe = fs::read_symlink("/proc/self/exe", error);
  if (!error) {
    const fs::path installed = exe.parent_path().parent_path() / "share" / "mato" / "web";
    if (fs::is_regular_file(installed / "viewer.js")) return installed.string();
  }
  return MATO_BUILD_WEB_DIR;
}

void write_view_assets(const std::string& web_dir, const std::string& dir) {
  fs::create_directories(dir);
  for (const char* name : kAssets) {
    const fs::path from = fs::path(web_dir) / name;
    ensure(fs::is_regular_file(from),
           "mato view: '{}' is missing (three.js comes from Debian's libjs-three: "
           "deploy/mato-dev deps, then rebuild)",
           from.string());
    fs::copy_file(from, fs::path(dir) / name, fs::copy_options::overwrite_existing);
  }
}

std::string write_view_page(const std::string& dir, const std::string& stem,
                            const nlohmann::json& view) {
  const std::string data_name = stem + ".data.js";
  write_file(fs::path(dir) / data_name, "window.MATO_VIEW = " + view.dump() + ";\n");
  const std::string title = html_escape("mato view: " + view.value("title", std::string()));
  const fs::path page = fs::path(dir) / (stem + ".html");
  write_file(
      page,
      "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>" + title +
          "</title>\n<link rel=\"stylesheet\" href=\"viewer.css\">\n" + kErrorCatcher +
          "</head><body>\n<div id=\"view\"></div>\n<div id=\"panel\"><div id=\"title\">" + title +
          "</div><div id=\"status\" data-state=\"loading\">loading</div></div>\n"
          "<script src=\"three.min.js\"></script>\n<script src=\"OrbitControls.js\"></script>\n"
          "<script src=\"" +
          data_name +
          "\"></script>\n<script src=\"viewer.js\"></script>\n"
          "</body></html>\n");
  return page.string();
}

}  // namespace mato::cli
