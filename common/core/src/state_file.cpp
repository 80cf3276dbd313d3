#include "mato/core/state_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <system_error>

#include "mato/core/error.hpp"

namespace mato {
namespace {

void write_all(int fd, const std::string& text, const std::filesystem::path& path) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) fail("{}: write failed: {}", path.string(), std::strerror(errno));
    done += static_cast<std::size_t>(n);
  }
}

int sync(const FileSync& hook, int fd) { return hook ? hook(fd) : ::fsync(fd); }

// The rename is durable only once the directory is: a failure here is the write's failure.
void sync_directory(const std::filesystem::path& file, const FileSync& hook) {
  const std::filesystem::path dir = file.parent_path().empty() ? "." : file.parent_path();
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0)
    fail("{}: replaced, but its directory {} cannot be opened to make that durable: {}",
         file.string(), dir.string(), std::strerror(errno));
  const int rc = sync(hook, fd);
  const int error = errno;
  ::close(fd);
  if (rc != 0)
    fail(
        "{}: replaced, but the fsync of its directory {} failed: {} (the change may not survive a crash)",
        file.string(), dir.string(), std::strerror(error));
}

}  // namespace

std::string state_record_text(std::string text) {
  for (char& c : text)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = '?';
  return text;
}

StateFileContents read_state_file(const std::filesystem::path& path, const std::string& kind) {
  StateFileContents out;
  std::error_code ec;
  const bool exists = std::filesystem::exists(path, ec);
  if (ec) {
    out.exists = true;
    out.problem = fmt::format("{}: cannot be examined: {}", path.string(), ec.message());
    return out;
  }
  if (!exists) return out;
  out.exists = true;
  std::ifstream in(path);
  if (!in) {
    out.problem = fmt::format("{}: cannot be read: {}", path.string(), std::strerror(errno));
    return out;
  }
  std::string line;
  if (!std::getline(in, line) || line != kind) {
    out.problem = fmt::format("{}: not a '{}' file (first line '{}')", path.string(), kind, line);
    return out;
  }
  while (std::getline(in, line)) out.records.push_back(line);
  if (in.bad()) out.problem = fmt::format("{}: read failed", path.string());
  return out;
}

void write_state_file(const std::filesystem::path& path, const std::string& kind,
                      const std::vector<std::string>& records, const FileSync& hook) {
  std::string text = kind + "\n";
  for (const std::string& record : records) text += state_record_text(record) + "\n";
  const std::filesystem::path temporary = path.string() + ".tmp";
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) fail("{}: cannot create: {}", temporary.string(), std::strerror(errno));
  try {
    write_all(fd, text, temporary);
    if (sync(hook, fd) != 0) fail("{}: fsync failed: {}", temporary.string(), std::strerror(errno));
  } catch (...) {
    ::close(fd);
    throw;
  }
  ::close(fd);
  if (::rename(temporary.c_str(), path.c_str()) != 0)
    fail("{}: cannot replace with {}: {}", path.string(), temporary.string(), std::strerror(errno));
  sync_directory(path, hook);
}

}  // namespace mato
