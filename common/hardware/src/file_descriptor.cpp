#include "mato/hardware/file_descriptor.hpp"

#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "mato/core/error.hpp"

namespace mato::hardware {

void FileDescriptor::reset() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

FileDescriptorPair make_seqpacket_pair() {
  int fds[2] = {-1, -1};
  if (::socketpair(AF_UNIX, SOCK_SEQPACKET | SOCK_CLOEXEC, 0, fds) != 0)
    fail("socketpair(AF_UNIX, SOCK_SEQPACKET): {}", std::strerror(errno));
  return {FileDescriptor(fds[0]), FileDescriptor(fds[1])};
}

}  // namespace mato::hardware
