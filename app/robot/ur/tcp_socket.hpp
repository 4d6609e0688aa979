#pragma once

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

/// Small POSIX TCP helpers with deadlines, shared by the RTDE and dashboard clients and fake_ur.
namespace cellguard::robot {

/// A connection or listening failure at an I/O boundary (bad host, refused, timed out).
class NetError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Owns one file descriptor; closes it on destruction. Movable, not copyable.
class Socket {
 public:
  Socket() = default;
  explicit Socket(int fd) : fd_(fd) {}
  Socket(Socket&& other) noexcept : fd_(other.release()) {}
  Socket& operator=(Socket&& other) noexcept;
  Socket(const Socket&) = delete;
  Socket& operator=(const Socket&) = delete;
  ~Socket() { close(); }

  int fd() const { return fd_; }
  bool valid() const { return fd_ >= 0; }
  int release();
  void close();
  /// shutdown(SHUT_RDWR): wakes a thread blocked on the socket; the fd stays open.
  void shutdown();

 private:
  int fd_ = -1;
};

/// Connects to host:port (numeric IPv4/IPv6 or a name) within `timeout` [s]; TCP_NODELAY set.
/// Throws NetError naming the address and the cause.
Socket connectTcp(const std::string& host, int port, double timeout);

/// Listens on host:port (port 0: a free one); returns the socket and sets `bound_port`.
/// SO_REUSEADDR is set so a restarted server can take the same port. Throws NetError.
Socket listenTcp(const std::string& host, int port, int& bound_port);

/// Writes all bytes within `timeout` [s]; never raises SIGPIPE. False on error or timeout (the
/// stream may then hold a partial message: the caller must drop the connection).
bool writeAll(int fd, const std::uint8_t* data, std::size_t size, double timeout);

/// Waits until `fd` is readable for at most `timeout` [s]: 1 readable (or closed), 0 timeout,
/// -1 error.
int waitReadable(int fd, double timeout);

/// One recv() of at most `size` bytes without blocking: >0 bytes, 0 peer closed, -1 error,
/// -2 nothing available now.
long readSome(int fd, std::uint8_t* data, std::size_t size);

}  // namespace cellguard::robot
