#include <fcntl.h>
#include <linux/spi/spidev.h>
#include <sys/ioctl.h>

#include <cerrno>
#include <cstring>

#include "mato/core/error.hpp"
#include "mato/hardware/spi_transport.hpp"

namespace mato::hardware {
namespace {

void configure(int fd, const std::string& device, const SpidevOptions& options) {
  auto check = [&](int rc, const char* what) {
    ensure(rc >= 0, "spidev {}: setting {} failed: {}", device, what, std::strerror(errno));
  };
  std::uint8_t mode = options.mode;
  std::uint8_t bits = options.bits_per_word;
  std::uint32_t speed = options.speed_hz;
  check(ioctl(fd, SPI_IOC_WR_MODE, &mode), "SPI mode");
  check(ioctl(fd, SPI_IOC_RD_MODE, &mode), "SPI mode (read back)");
  check(ioctl(fd, SPI_IOC_WR_BITS_PER_WORD, &bits), "bits per word");
  check(ioctl(fd, SPI_IOC_RD_BITS_PER_WORD, &bits), "bits per word (read back)");
  check(ioctl(fd, SPI_IOC_WR_MAX_SPEED_HZ, &speed), "max speed");
  check(ioctl(fd, SPI_IOC_RD_MAX_SPEED_HZ, &speed), "max speed (read back)");
  ensure(mode == options.mode && bits == options.bits_per_word,
         "spidev {}: the driver kept mode {} / {} bits instead of mode {} / {} bits", device, mode,
         bits, options.mode, options.bits_per_word);
}

}  // namespace

SpidevTransport::SpidevTransport(SpidevOptions options) : options_(std::move(options)) {
  ensure(options_.speed_hz > 0, "spidev: speed_hz must be positive");
  for (std::size_t b = 0; b < devices_.size(); ++b) {
    const std::string& device = options_.devices[b];
    FileDescriptor fd(::open(device.c_str(), O_RDWR | O_CLOEXEC));
    ensure(fd.valid(), "spidev: cannot open {} (spine board {}): {}", device, b,
           std::strerror(errno));
    configure(fd.get(), device, options_);
    devices_[b] = std::move(fd);
  }
}

bool SpidevTransport::transfer(int board, const SpineBuffer& tx, SpineBuffer& rx) {
  if (board < 0 || board >= kSpineBoards) {
    error_ = "no spine board " + std::to_string(board);
    return false;
  }
  spi_ioc_transfer message{};
  message.tx_buf = reinterpret_cast<std::uintptr_t>(tx.data());
  message.rx_buf = reinterpret_cast<std::uintptr_t>(rx.data());
  message.len = static_cast<std::uint32_t>(tx.size());
  message.speed_hz = options_.speed_hz;
  message.bits_per_word = options_.bits_per_word;
  message.delay_usecs = 0;
  message.cs_change = 0;
  const int rc =
      ioctl(devices_[static_cast<std::size_t>(board)].get(), SPI_IOC_MESSAGE(1), &message);
  if (rc < 0 || static_cast<std::size_t>(rc) != tx.size()) {
    error_ = options_.devices[static_cast<std::size_t>(board)] + ": SPI_IOC_MESSAGE " +
             (rc < 0 ? std::string(std::strerror(errno))
                     : "transferred " + std::to_string(rc) + " bytes");
    return false;
  }
  return true;
}

std::string SpidevTransport::describe() const {
  return fmt::format("spidev {} {} mode {} {} bits {} Hz", options_.devices[0], options_.devices[1],
                     options_.mode, options_.bits_per_word, options_.speed_hz);
}

}  // namespace mato::hardware
