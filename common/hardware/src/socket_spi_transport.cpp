#include <poll.h>
#include <sys/socket.h>

#include <cerrno>
#include <cstring>

#include "mato/core/error.hpp"
#include "mato/hardware/spi_transport.hpp"

namespace mato::hardware {

SocketSpiTransport::SocketSpiTransport(std::array<FileDescriptor, kSpineBoards> boards,
                                       Nanoseconds reply_timeout)
    : boards_(std::move(boards)), reply_timeout_(reply_timeout) {
  for (std::size_t b = 0; b < boards_.size(); ++b)
    ensure(boards_[b].valid(), "emulated spine: board {} has no socket", b);
  ensure(reply_timeout_ > 0, "emulated spine: reply timeout must be positive");
}

bool SocketSpiTransport::transfer(int board, const SpineBuffer& tx, SpineBuffer& rx) {
  if (board < 0 || board >= kSpineBoards) {
    error_ = "no spine board " + std::to_string(board);
    return false;
  }
  const int fd = boards_[static_cast<std::size_t>(board)].get();
  // Discard replies to transfers that already timed out.
  while (::recv(fd, rx.data(), rx.size(), MSG_DONTWAIT) > 0) {
  }
  if (::send(fd, tx.data(), tx.size(), MSG_NOSIGNAL) != static_cast<ssize_t>(tx.size())) {
    error_ = fmt::format("emulated spine board {}: send: {}", board, std::strerror(errno));
    return false;
  }
  pollfd p{fd, POLLIN, 0};
  const int timeout_ms = static_cast<int>((reply_timeout_ + 999'999) / 1'000'000);
  const int ready = ::poll(&p, 1, timeout_ms);
  if (ready <= 0) {
    error_ = fmt::format("emulated spine board {}: no reply within {} ms", board, timeout_ms);
    return false;
  }
  const ssize_t n = ::recv(fd, rx.data(), rx.size(), 0);
  if (n != static_cast<ssize_t>(rx.size())) {
    error_ = n < 0 ? fmt::format("emulated spine board {}: recv: {}", board, std::strerror(errno))
                   : fmt::format("emulated spine board {}: reply of {} bytes, expected {}", board,
                                 n, rx.size());
    return false;
  }
  return true;
}

std::string SocketSpiTransport::describe() const {
  return "emulated spine (local SOCK_SEQPACKET sockets)";
}

}  // namespace mato::hardware
