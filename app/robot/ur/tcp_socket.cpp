#include "app/robot/ur/tcp_socket.hpp"

#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>

namespace cellguard::robot {

namespace {

using Clock = std::chrono::steady_clock;

int toMs(double seconds) {
  if (seconds <= 0) return 0;
  return static_cast<int>(seconds * 1000.0 + 0.999);
}

double secondsLeft(Clock::time_point deadline) {
  return std::chrono::duration<double>(deadline - Clock::now()).count();
}

std::string where(const std::string& host, int port) { return host + ":" + std::to_string(port); }

/// Non-blocking connect to one resolved address, finished within the deadline.
int connectOne(const addrinfo* ai, Clock::time_point deadline, std::string& error) {
  int fd = ::socket(ai->ai_family, ai->ai_socktype | SOCK_CLOEXEC | SOCK_NONBLOCK, ai->ai_protocol);
  if (fd < 0) {
    error = std::strerror(errno);
    return -1;
  }
  if (::connect(fd, ai->ai_addr, ai->ai_addrlen) != 0 && errno != EINPROGRESS) {
    error = std::strerror(errno);
    ::close(fd);
    return -1;
  }
  pollfd p{fd, POLLOUT, 0};
  const int n = ::poll(&p, 1, toMs(secondsLeft(deadline)));
  int so_error = 0;
  socklen_t len = sizeof so_error;
  if (n <= 0) {
    error = n == 0 ? "timed out" : std::strerror(errno);
  } else if (::getsockopt(fd, SOL_SOCKET, SO_ERROR, &so_error, &len) != 0 || so_error != 0) {
    error = std::strerror(so_error != 0 ? so_error : errno);
  } else {
    return fd;
  }
  ::close(fd);
  return -1;
}

}  // namespace

Socket& Socket::operator=(Socket&& other) noexcept {
  if (this != &other) {
    close();
    fd_ = other.release();
  }
  return *this;
}

int Socket::release() {
  const int fd = fd_;
  fd_ = -1;
  return fd;
}

void Socket::close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

void Socket::shutdown() {
  if (fd_ >= 0) ::shutdown(fd_, SHUT_RDWR);
}

Socket connectTcp(const std::string& host, int port, double timeout) {
  const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                           std::chrono::duration<double>(timeout));
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* list = nullptr;
  const std::string service = std::to_string(port);
  const int rc = ::getaddrinfo(host.c_str(), service.c_str(), &hints, &list);
  if (rc != 0) throw NetError("connect " + where(host, port) + ": " + ::gai_strerror(rc));
  std::string error = "no address";
  int fd = -1;
  for (const addrinfo* ai = list; ai != nullptr && fd < 0; ai = ai->ai_next) {
    fd = connectOne(ai, deadline, error);
  }
  ::freeaddrinfo(list);
  if (fd < 0) throw NetError("connect " + where(host, port) + ": " + error);
  const int flags = ::fcntl(fd, F_GETFL);
  ::fcntl(fd, F_SETFL, flags & ~O_NONBLOCK);
  const int one = 1;
  ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
  return Socket(fd);
}

Socket listenTcp(const std::string& host, int port, int& bound_port) {
  addrinfo hints{};
  hints.ai_family = AF_INET;
  hints.ai_socktype = SOCK_STREAM;
  hints.ai_flags = AI_PASSIVE | AI_NUMERICHOST;
  addrinfo* ai = nullptr;
  const std::string service = std::to_string(port);
  const int rc = ::getaddrinfo(host.c_str(), service.c_str(), &hints, &ai);
  if (rc != 0) throw NetError("listen " + where(host, port) + ": " + ::gai_strerror(rc));
  Socket s(::socket(ai->ai_family, ai->ai_socktype | SOCK_CLOEXEC, ai->ai_protocol));
  const int one = 1;
  bool ok = s.valid() && ::setsockopt(s.fd(), SOL_SOCKET, SO_REUSEADDR, &one, sizeof one) == 0 &&
            ::bind(s.fd(), ai->ai_addr, ai->ai_addrlen) == 0 && ::listen(s.fd(), 8) == 0;
  ::freeaddrinfo(ai);
  if (!ok) throw NetError("listen " + where(host, port) + ": " + std::strerror(errno));
  sockaddr_in addr{};
  socklen_t len = sizeof addr;
  ::getsockname(s.fd(), reinterpret_cast<sockaddr*>(&addr), &len);
  bound_port = ntohs(addr.sin_port);
  return s;
}

bool writeAll(int fd, const std::uint8_t* data, std::size_t size, double timeout) {
  if (fd < 0) return false;
  const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                           std::chrono::duration<double>(timeout));
  std::size_t done = 0;
  while (done < size) {
    const ssize_t n = ::send(fd, data + done, size - done, MSG_NOSIGNAL | MSG_DONTWAIT);
    if (n > 0) {
      done += static_cast<std::size_t>(n);
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK) return false;
    const double left = secondsLeft(deadline);
    if (left <= 0) return false;
    pollfd p{fd, POLLOUT, 0};
    if (::poll(&p, 1, toMs(left)) <= 0) return false;
  }
  return true;
}

int waitReadable(int fd, double timeout) {
  if (fd < 0) return -1;
  pollfd p{fd, POLLIN, 0};
  const int n = ::poll(&p, 1, toMs(timeout));
  if (n < 0) return errno == EINTR ? 0 : -1;
  return n == 0 ? 0 : 1;
}

long readSome(int fd, std::uint8_t* data, std::size_t size) {
  const ssize_t n = ::recv(fd, data, size, MSG_DONTWAIT);
  if (n >= 0) return static_cast<long>(n);
  if (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR) return -2;
  return -1;
}

}  // namespace cellguard::robot
