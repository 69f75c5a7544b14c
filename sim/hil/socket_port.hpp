// SPDX-License-Identifier: MIT
#pragma once
#include <cstddef>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <utility>

namespace sim::hil {

/// Thrown for a link that cannot be opened; the message names the address or device and why.
struct LinkError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// A byte stream on a file descriptor (TCP connection, socketpair end, serial device), modelling
/// hal::SerialPort: reads never block; writes wait until the bytes are taken (the simulator side
/// may wait, the firmware side never does). A peer that closes or resets the stream makes it
/// closed(), never a signal: sockets are written with MSG_NOSIGNAL.
class SocketPort {
 public:
  SocketPort() = default;
  explicit SocketPort(int fd);
  ~SocketPort();
  SocketPort(SocketPort&& o) noexcept
      : fd_(std::exchange(o.fd_, -1)),
        closed_(o.closed_),
        is_socket_(o.is_socket_),
        close_reason_(std::move(o.close_reason_)) {}
  SocketPort& operator=(SocketPort&& o) noexcept;
  SocketPort(const SocketPort&) = delete;
  SocketPort& operator=(const SocketPort&) = delete;

  std::size_t write(std::span<const std::uint8_t> out);
  std::size_t read(std::span<std::uint8_t> in);
  std::uint32_t dropped() const { return 0; }
  /// Waits up to timeout_ms for bytes to read; false on time-out.
  bool wait_readable(int timeout_ms) const;
  /// True once the peer has closed the stream (or it failed: reset, I/O error).
  bool closed() const { return closed_; }
  /// Why closed() became true, e.g. "closed by the peer", "Connection reset by peer".
  const std::string& close_reason() const { return close_reason_; }
  bool is_open() const { return fd_ >= 0; }

  /// Listens on host:port (TCP, IPv4), accepts one client, stops listening. `on_listening` is
  /// called with the bound port once the socket listens (port 0 picks a free one).
  template <class OnListening>
  static SocketPort accept_tcp(const std::string& host, std::uint16_t port, int timeout_ms,
                               OnListening&& on_listening) {
    const auto [listen_fd, bound] = listen_tcp(host, port);
    on_listening(bound);
    return accept_one(listen_fd, host, bound, timeout_ms);
  }
  /// Opens a serial device raw, 8N1, at `baud`.
  static SocketPort open_serial(const std::string& path, std::uint32_t baud);
  /// Two connected ends (AF_UNIX socketpair), for in-process tests.
  static std::pair<SocketPort, SocketPort> pair();

 private:
  static std::pair<int, std::uint16_t> listen_tcp(const std::string& host, std::uint16_t port);
  static SocketPort accept_one(int listen_fd, const std::string& host, std::uint16_t port,
                               int timeout_ms);

  void mark_closed(std::string reason);

  int fd_ = -1;
  bool closed_ = false;
  bool is_socket_ =
      false;  ///< writes use send(MSG_NOSIGNAL): a reset peer is an error, not SIGPIPE
  std::string close_reason_;
};

}  // namespace sim::hil
