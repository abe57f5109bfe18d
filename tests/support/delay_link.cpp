// vti_delay_link: a point-to-point IP link with a fixed one-way delay between two network
// namespaces, for the two-host test (tests/cli/test_two_hosts.cpp) on kernels without the
// netem qdisc. It opens a TUN device in each namespace (setns to /run/netns/NAME before
// TUNSETIFF: a TUN device lives in the namespace of the process that creates it) and copies
// every IP packet read from one device to the other once `delay_us` have passed since it
// was read: one queue per direction, in order, so the link delays but never reorders or
// drops. The caller gives the devices their addresses (`ip addr add A peer B dev ...`).
//   vti_delay_link NS_A DEV_A NS_B DEV_B DELAY_US
// Prints "ready PID" on stdout once both devices exist, then runs until SIGTERM or SIGINT.
// The delay is a floor: the copy is made when ppoll wakes after the due time (tens of µs
// later on a loaded machine).
#include <fcntl.h>
#include <linux/if.h>
#include <linux/if_tun.h>
#include <poll.h>
#include <sched.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <string>
#include <vector>

namespace {

volatile std::sig_atomic_t g_stop = 0;
void on_signal(int) { g_stop = 1; }

[[noreturn]] void die(const std::string& what) {
  std::fprintf(stderr, "vti_delay_link: %s: %s\n", what.c_str(), std::strerror(errno));
  std::exit(1);
}

// A TUN device named `dev` in network namespace `ns`; this process returns to its own
// namespace afterwards (`home`).
int open_tun_in(const std::string& ns, const std::string& dev, int home) {
  const std::string path = "/run/netns/" + ns;
  const int nsfd = open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (nsfd < 0) die("opening " + path);
  if (setns(nsfd, CLONE_NEWNET) != 0) die("entering " + path);
  close(nsfd);
  const int fd = open("/dev/net/tun", O_RDWR | O_CLOEXEC | O_NONBLOCK);
  if (fd < 0) die("opening /dev/net/tun");
  ifreq ifr{};
  ifr.ifr_flags = IFF_TUN | IFF_NO_PI;  // bare IP packets, no packet-information header
  std::snprintf(ifr.ifr_name, IFNAMSIZ, "%s", dev.c_str());
  if (ioctl(fd, TUNSETIFF, &ifr) != 0) die("creating TUN device " + dev + " in " + ns);
  if (setns(home, CLONE_NEWNET) != 0) die("returning to the original namespace");
  return fd;
}

using Clock = std::chrono::steady_clock;
struct Packet {
  Clock::time_point due;
  std::vector<char> bytes;
};

}  // namespace

int main(int argc, char** argv) {
  if (argc != 6) {
    std::fprintf(stderr, "usage: vti_delay_link NS_A DEV_A NS_B DEV_B DELAY_US\n");
    return 2;
  }
  char* end = nullptr;
  const double delay_us = std::strtod(argv[5], &end);
  if (*end != '\0' || !(delay_us >= 0 && delay_us <= 1e7)) {
    std::fprintf(stderr, "vti_delay_link: DELAY_US '%s': expected 0 .. 1e7\n", argv[5]);
    return 2;
  }
  const auto delay = std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double, std::micro>(delay_us));
  const int home = open("/proc/self/ns/net", O_RDONLY | O_CLOEXEC);
  if (home < 0) die("opening /proc/self/ns/net");
  const int fd[2] = {open_tun_in(argv[1], argv[2], home), open_tun_in(argv[3], argv[4], home)};
  std::signal(SIGTERM, on_signal);
  std::signal(SIGINT, on_signal);
  std::printf("ready %d\n", static_cast<int>(getpid()));
  std::fflush(stdout);

  std::deque<Packet> queue[2];  // queue[i]: read from fd[i], to be written to fd[1 - i]
  std::vector<char> buf(65536);
  while (!g_stop) {
    // Sleep until a packet arrives or the first queued one is due.
    timespec wait{1, 0};
    const auto now = Clock::now();
    for (const auto& q : queue) {
      if (q.empty()) continue;
      const auto left = std::max(Clock::duration::zero(), q.front().due - now);
      const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(left).count();
      const long long cur = wait.tv_sec * 1000000000LL + wait.tv_nsec;
      if (ns < cur) wait = {static_cast<time_t>(ns / 1000000000LL), static_cast<long>(ns % 1000000000LL)};
    }
    pollfd p[2] = {{fd[0], POLLIN, 0}, {fd[1], POLLIN, 0}};
    if (ppoll(p, 2, &wait, nullptr) < 0 && errno != EINTR) die("ppoll");
    const auto t = Clock::now();
    for (int i = 0; i < 2; ++i) {
      if (!(p[i].revents & POLLIN)) continue;
      for (;;) {  // everything waiting on this device
        const ssize_t n = read(fd[i], buf.data(), buf.size());
        if (n < 0) {
          if (errno == EAGAIN || errno == EINTR) break;
          die("reading a packet");
        }
        queue[i].push_back({t + delay, std::vector<char>(buf.begin(), buf.begin() + n)});
      }
    }
    for (int i = 0; i < 2; ++i) {
      while (!queue[i].empty() && queue[i].front().due <= t) {
        const auto& pkt = queue[i].front().bytes;
        // A full device queue drops the packet, as a congested link would (the test's
        // traffic is far below that), and so does a device not up yet (EIO).
        if (write(fd[1 - i], pkt.data(), pkt.size()) < 0 && errno != EAGAIN && errno != EIO &&
            errno != ENOBUFS)
          die("writing a packet");
        queue[i].pop_front();
      }
    }
  }
  return 0;
}
