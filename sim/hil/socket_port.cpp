// SPDX-License-Identifier: MIT
#include "sim/hil/socket_port.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <termios.h>
#include <unistd.h>
#include <cerrno>
#include <cstring>

namespace sim::hil {
namespace {

std::string errno_text() {
  return std::strerror(errno);
}

void set_nonblocking(int fd) {
  const int flags = ::fcntl(fd, F_GETFL, 0);
  ::fcntl(fd, F_SETFL, flags | O_NONBLOCK);
}

speed_t baud_constant(std::uint32_t baud) {
  switch (baud) {
    case 57600:
      return B57600;
    case 115200:
      return B115200;
    case 230400:
      return B230400;
    case 460800:
      return B460800;
    case 921600:
      return B921600;
    case 1500000:
      return B1500000;
    case 3000000:
      return B3000000;
    default:
      return B0;
  }
}

}  // namespace

SocketPort::SocketPort(int fd) : fd_(fd) {
  if (fd_ >= 0) {
    set_nonblocking(fd_);
    struct stat st {};
    is_socket_ = ::fstat(fd_, &st) == 0 && S_ISSOCK(st.st_mode);
  }
}

void SocketPort::mark_closed(std::string reason) {
  if (!closed_) close_reason_ = std::move(reason);
  closed_ = true;
}

SocketPort::~SocketPort() {
  if (fd_ >= 0) ::close(fd_);
}

SocketPort& SocketPort::operator=(SocketPort&& o) noexcept {
  if (this != &o) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = std::exchange(o.fd_, -1);
    closed_ = o.closed_;
    is_socket_ = o.is_socket_;
    close_reason_ = std::move(o.close_reason_);
  }
  return *this;
}

std::size_t SocketPort::write(std::span<const std::uint8_t> out) {
  std::size_t sent = 0;
  while (sent < out.size() && fd_ >= 0 && !closed_) {
    const std::uint8_t* p = out.data() + sent;
    const std::size_t len = out.size() - sent;
    const ssize_t n = is_socket_ ? ::send(fd_, p, len, MSG_NOSIGNAL) : ::write(fd_, p, len);
    if (n > 0) {
      sent += static_cast<std::size_t>(n);
    } else if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR)) {
      pollfd pf{fd_, POLLOUT, 0};
      if (::poll(&pf, 1, 1000) <= 0) break;  // the peer stopped reading: give up on the rest
    } else {
      mark_closed(n < 0 ? errno_text() : "the peer took no bytes");
      break;
    }
  }
  return sent;
}

std::size_t SocketPort::read(std::span<std::uint8_t> in) {
  if (fd_ < 0 || in.empty()) return 0;
  const ssize_t n = ::read(fd_, in.data(), in.size());
  if (n > 0) return static_cast<std::size_t>(n);
  if (n == 0) {
    mark_closed("closed by the peer");
  } else if (errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR) {
    mark_closed(errno_text());
  }
  return 0;
}

bool SocketPort::wait_readable(int timeout_ms) const {
  if (fd_ < 0) return false;
  pollfd p{fd_, POLLIN, 0};
  return ::poll(&p, 1, timeout_ms) > 0;
}

std::pair<int, std::uint16_t> SocketPort::listen_tcp(const std::string& host, std::uint16_t port) {
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(port);
  if (::inet_pton(AF_INET, host.c_str(), &addr.sin_addr) != 1) {
    throw LinkError("listen address '" + host + "': not an IPv4 address");
  }
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  if (fd < 0) throw LinkError("socket: " + errno_text());
  const int one = 1;
  ::setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  if (::bind(fd, reinterpret_cast<const sockaddr*>(&addr), sizeof addr) != 0 ||
      ::listen(fd, 1) != 0) {
    const std::string why = errno_text();
    ::close(fd);
    throw LinkError("listen on " + host + ":" + std::to_string(port) + ": " + why);
  }
  socklen_t len = sizeof addr;
  ::getsockname(fd, reinterpret_cast<sockaddr*>(&addr), &len);
  return {fd, ntohs(addr.sin_port)};
}

SocketPort SocketPort::accept_one(int listen_fd, const std::string& host, std::uint16_t port,
                                  int timeout_ms) {
  pollfd p{listen_fd, POLLIN, 0};
  if (::poll(&p, 1, timeout_ms) <= 0) {
    ::close(listen_fd);
    throw LinkError("listen on " + host + ":" + std::to_string(port) +
                    ": no client connected within " + std::to_string(timeout_ms) + " ms");
  }
  const int fd = ::accept(listen_fd, nullptr, nullptr);
  ::close(listen_fd);
  if (fd < 0)
    throw LinkError("accept on " + host + ":" + std::to_string(port) + ": " + errno_text());
  const int one = 1;
  ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);  // lock-step: every frame at once
  return SocketPort(fd);
}

SocketPort SocketPort::open_serial(const std::string& path, std::uint32_t baud) {
  const speed_t speed = baud_constant(baud);
  if (speed == B0) throw LinkError("--baud " + std::to_string(baud) + ": unsupported rate");
  const int fd = ::open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK);
  if (fd < 0) throw LinkError("serial device '" + path + "': " + errno_text());
  termios t{};
  if (::tcgetattr(fd, &t) != 0) {
    const std::string why = errno_text();
    ::close(fd);
    throw LinkError("serial device '" + path + "': not a terminal (" + why + ")");
  }
  ::cfmakeraw(&t);
  ::cfsetispeed(&t, speed);
  ::cfsetospeed(&t, speed);
  t.c_cflag |= CLOCAL | CREAD;
  ::tcsetattr(fd, TCSANOW, &t);
  return SocketPort(fd);
}

std::pair<SocketPort, SocketPort> SocketPort::pair() {
  int fds[2] = {-1, -1};
  if (::socketpair(AF_UNIX, SOCK_STREAM, 0, fds) != 0)
    throw LinkError("socketpair: " + errno_text());
  return {SocketPort(fds[0]), SocketPort(fds[1])};
}

}  // namespace sim::hil
