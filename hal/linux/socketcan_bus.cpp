// SocketCAN: CAN_RAW socket, ppoll to the deadline, kernel filters, error frames.
#include "hal/linux/socketcan_bus.hpp"

#include <linux/can.h>
#include <linux/can/error.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstring>
#include <ctime>

#include "hal/linux/linux_clock.hpp"
#include "hal/linux/socketcan_frames.hpp"

namespace auv::hal {
namespace {

bool is_later(int error_number) {
  return error_number == EAGAIN || error_number == EWOULDBLOCK || error_number == ENOBUFS;
}

}  // namespace

SocketCanBus::~SocketCanBus() {
  close();
}

void SocketCanBus::close() {
  if (fd_ >= 0) {
    (void)::close(fd_);
    fd_ = -1;
  }
}

const char* SocketCanBus::describe(OpenError error) {
  switch (error) {
    case OpenError::kNone:
      return "no error";
    case OpenError::kNameTooLong:
      return "interface name too long";
    case OpenError::kNoSuchInterface:
      return "no such network interface (on a host: ip link add dev vcan0 type vcan && "
             "ip link set up vcan0)";
    case OpenError::kNoCanSupport:
      return "the kernel has no SocketCAN support (modprobe can can-raw; vcan for a virtual "
             "bus)";
    case OpenError::kSocket:
      return "socket(PF_CAN, SOCK_RAW, CAN_RAW) failed";
    case OpenError::kSocketOption:
      return "setsockopt on the CAN socket failed";
    case OpenError::kBind:
      return "bind to the interface failed (is it a CAN interface, and up? ip link set up "
             "<name>)";
    case OpenError::kAlreadyOpen:
      return "the bus is already open";
  }
  return "unknown error";
}

SocketCanBus::OpenResult SocketCanBus::open(const char* interface_name) {
  if (fd_ >= 0) {
    return {OpenError::kAlreadyOpen, 0};
  }
  if (std::strlen(interface_name) >= IFNAMSIZ) {
    return {OpenError::kNameTooLong, ENAMETOOLONG};
  }
  // The interface first: if_nametoindex needs no CAN support, so a missing vcan0 is
  // reported as missing even on a kernel without CAN.
  const unsigned index = if_nametoindex(interface_name);
  if (index == 0) {
    return {OpenError::kNoSuchInterface, errno};
  }
  const int fd = ::socket(PF_CAN, SOCK_RAW | SOCK_NONBLOCK | SOCK_CLOEXEC, CAN_RAW);
  if (fd < 0) {
    const int e = errno;
    return {
        e == EAFNOSUPPORT || e == EPROTONOSUPPORT ? OpenError::kNoCanSupport : OpenError::kSocket,
        e};
  }
  const can_err_mask_t error_mask = CAN_ERR_MASK;  // every error class: counted
  const int on = 1;
  std::array<can_filter, 1> all{};
  const std::size_t n = socketcan::build_kernel_filters({}, all);
  if (setsockopt(fd, SOL_CAN_RAW, CAN_RAW_ERR_FILTER, &error_mask, sizeof error_mask) != 0 ||
      setsockopt(fd, SOL_SOCKET, SO_RXQ_OVFL, &on, sizeof on) != 0 ||
      setsockopt(fd, SOL_CAN_RAW, CAN_RAW_FILTER, all.data(),
                 static_cast<socklen_t>(n * sizeof(can_filter))) != 0) {
    const int e = errno;
    (void)::close(fd);
    return {OpenError::kSocketOption, e};
  }
  sockaddr_can address{};
  address.can_family = AF_CAN;
  address.can_ifindex = static_cast<int>(index);
  if (bind(fd, reinterpret_cast<const sockaddr*>(&address), sizeof address) != 0) {
    const int e = errno;
    (void)::close(fd);
    return {OpenError::kBind, e};
  }
  fd_ = fd;
  counters_ = CanBusCounters{};
  return {};
}

IoStatus SocketCanBus::send(const CanFrame& frame) {
  can_frame out{};
  if (fd_ < 0 || !socketcan::to_kernel(frame, out)) {
    ++counters_.tx_errors;
    return IoStatus::kError;
  }
  const ssize_t written = ::write(fd_, &out, sizeof out);
  if (written == static_cast<ssize_t>(sizeof out)) {
    ++counters_.tx_frames;
    return IoStatus::kOk;
  }
  if (written < 0 && is_later(errno)) {
    ++counters_.tx_later;
    return IoStatus::kLater;
  }
  ++counters_.tx_errors;
  return IoStatus::kError;
}

IoStatus SocketCanBus::read_one(CanFrame& frame) {
  for (;;) {
    can_frame in{};
    iovec io{&in, sizeof in};
    alignas(cmsghdr) std::array<char, CMSG_SPACE(sizeof(std::uint32_t))> control{};
    msghdr message{};
    message.msg_iov = &io;
    message.msg_iovlen = 1;
    message.msg_control = control.data();
    message.msg_controllen = control.size();
    const ssize_t got = ::recvmsg(fd_, &message, MSG_DONTWAIT);
    if (got < 0) {
      if (is_later(errno) || errno == EINTR) {
        return IoStatus::kLater;
      }
      ++counters_.rx_errors;
      return IoStatus::kError;
    }
    for (cmsghdr* c = CMSG_FIRSTHDR(&message); c != nullptr; c = CMSG_NXTHDR(&message, c)) {
      if (c->cmsg_level == SOL_SOCKET && c->cmsg_type == SO_RXQ_OVFL) {
        std::uint32_t dropped = 0;  // the socket's running total
        std::memcpy(&dropped, CMSG_DATA(c), sizeof dropped);
        counters_.rx_overflows = dropped;
      }
    }
    if (got != static_cast<ssize_t>(sizeof in)) {
      ++counters_.rx_errors;  // not a classic frame (CAN FD is not enabled): skip it
      continue;
    }
    if (socketcan::from_kernel(in, frame) != socketcan::Received::kError) {
      ++counters_.rx_frames;
      return IoStatus::kOk;
    }
    ++counters_.error_frames;
    const socketcan::ErrorEvent e = socketcan::decode_error(in);
    if (e.bus_off && !counters_.bus_off) {
      ++counters_.bus_off_events;
    }
    counters_.bus_off = (counters_.bus_off || e.bus_off) && !e.restarted;
    if (e.rx_overflow) {
      ++counters_.rx_overflows;
    }
  }
}

IoStatus SocketCanBus::receive(CanFrame& frame, Micros deadline_us) {
  if (fd_ < 0) {
    return IoStatus::kError;
  }
  for (;;) {
    const IoStatus status = read_one(frame);
    if (status != IoStatus::kLater) {
      return status;
    }
    const Micros remaining_us = deadline_us - monotonic_now_us();
    if (remaining_us <= 0) {
      return IoStatus::kLater;
    }
    pollfd p{fd_, POLLIN, 0};
    timespec timeout{};
    timeout.tv_sec = static_cast<time_t>(remaining_us / 1'000'000);
    timeout.tv_nsec = static_cast<long>((remaining_us % 1'000'000) * 1'000);
    const int ready = ::ppoll(&p, 1, &timeout, nullptr);
    if (ready == 0 || (ready < 0 && errno == EINTR)) {
      return IoStatus::kLater;  // deadline, or a signal: the caller decides what is next
    }
    if (ready < 0 || (p.revents & (POLLERR | POLLHUP | POLLNVAL)) != 0) {
      ++counters_.rx_errors;
      return IoStatus::kError;
    }
  }
}

IoStatus SocketCanBus::set_filters(std::span<const CanFilter> filters) {
  std::array<can_filter, kMaxCanFilters> kernel{};
  const std::size_t n = socketcan::build_kernel_filters(filters, kernel);
  if (fd_ < 0 || n == 0) {
    return IoStatus::kError;
  }
  if (setsockopt(fd_, SOL_CAN_RAW, CAN_RAW_FILTER, kernel.data(),
                 static_cast<socklen_t>(n * sizeof(can_filter))) != 0) {
    return IoStatus::kError;
  }
  return IoStatus::kOk;
}

}  // namespace auv::hal
