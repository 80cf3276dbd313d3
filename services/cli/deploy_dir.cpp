#include "deploy_dir.hpp"

#include <unistd.h>

#include <filesystem>

namespace mato::cli {

std::string default_deploy_dir() {
  namespace fs = std::filesystem;
  std::error_code error;
  const fs::path exe = fs::read_symlink("/proc/self/exe", error);
  if (!error) {
    const fs::path installed = exe.parent_path().parent_path() / "share" / "mato";
    if (fs::is_directory(installed / "motions")) return installed.string();
  }
  return MATO_SOURCE_DEPLOY_DIR;
}

}  // namespace mato::cli
