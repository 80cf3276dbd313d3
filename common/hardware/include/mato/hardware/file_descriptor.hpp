#pragma once
// An owned POSIX file descriptor, closed when the owner goes.
#include <utility>

namespace mato::hardware {

class FileDescriptor {
 public:
  FileDescriptor() = default;
  explicit FileDescriptor(int fd) : fd_(fd) {}
  ~FileDescriptor() { reset(); }
  FileDescriptor(FileDescriptor&& other) noexcept : fd_(std::exchange(other.fd_, -1)) {}
  FileDescriptor& operator=(FileDescriptor&& other) noexcept {
    if (this != &other) {
      reset();
      fd_ = std::exchange(other.fd_, -1);
    }
    return *this;
  }
  FileDescriptor(const FileDescriptor&) = delete;
  FileDescriptor& operator=(const FileDescriptor&) = delete;

  int get() const { return fd_; }
  bool valid() const { return fd_ >= 0; }
  void reset();

 private:
  int fd_ = -1;
};

// Both ends of a local connection (socketpair).
struct FileDescriptorPair {
  FileDescriptor first;
  FileDescriptor second;
};

// A connected pair of AF_UNIX SOCK_SEQPACKET sockets: message boundaries are kept, so one
// send is one SPI transfer. Throws mato::Error on failure.
FileDescriptorPair make_seqpacket_pair();

}  // namespace mato::hardware
