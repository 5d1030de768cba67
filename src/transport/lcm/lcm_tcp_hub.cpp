#include "pedi/transport/lcm_tcp_hub.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <map>
#include <regex>
#include <stdexcept>
#include <vector>

namespace pedi::transport {
namespace {

constexpr std::uint32_t kMagicServer = 0x287617fa, kMagicClient = 0x287617fb;
constexpr std::uint32_t kVersion = 0x0100;
constexpr std::uint32_t kPublish = 1, kSubscribe = 2, kUnsubscribe = 3;
constexpr std::uint32_t kMaxChannel = 1024, kMaxData = 1u << 28;  // LCM_MAX_MESSAGE_SIZE

bool readFully(int fd, void* buf, std::size_t n) {
  auto* p = static_cast<char*>(buf);
  while (n > 0) {
    const ssize_t r = ::recv(fd, p, n, 0);
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) return false;
    p += r;
    n -= static_cast<std::size_t>(r);
  }
  return true;
}
bool writeFully(int fd, const void* buf, std::size_t n) {
  const auto* p = static_cast<const char*>(buf);
  while (n > 0) {
    const ssize_t r = ::send(fd, p, n, MSG_NOSIGNAL);
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) return false;
    p += r;
    n -= static_cast<std::size_t>(r);
  }
  return true;
}
bool readWord(int fd, std::uint32_t& v) {
  std::uint32_t n = 0;
  if (!readFully(fd, &n, 4)) return false;
  v = ntohl(n);
  return true;
}
void appendWord(std::vector<char>& buf, std::uint32_t v) {
  const std::uint32_t n = htonl(v);
  const char* p = reinterpret_cast<const char*>(&n);
  buf.insert(buf.end(), p, p + 4);
}

struct Subscription {
  std::string pattern;
  std::regex re;
  bool literal = false;  ///< not a valid regular expression: matched as the exact name
};

struct Client {
  int fd = -1;
  bool greeted = false;  ///< the client's magic word has been read
  std::vector<Subscription> subs;
  std::map<std::string, bool> matches;  ///< channel -> any subscription matches (cache)

  bool wants(const std::string& channel) {
    auto it = matches.find(channel);
    if (it != matches.end()) return it->second;
    bool m = false;
    for (const Subscription& s : subs)
      m = m || (s.literal ? s.pattern == channel : std::regex_match(channel, s.re));
    matches.emplace(channel, m);
    return m;
  }
};

}  // namespace

struct LcmTcpHub::State {
  int listen_fd = -1;
  std::vector<Client> clients;
  std::vector<char> channel, data, frame;
  std::string channel_name;
};

LcmTcpHub::LcmTcpHub(std::uint16_t port, const std::string& address)
    : state_(std::make_unique<State>()), address_(address) {
  sockaddr_in sa{};
  sa.sin_family = AF_INET;
  sa.sin_port = htons(port);
  if (inet_pton(AF_INET, address.c_str(), &sa.sin_addr) != 1)
    throw std::runtime_error("LcmTcpHub: not an IPv4 address: " + address);
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  if (fd < 0) throw std::runtime_error(std::string("LcmTcpHub: socket: ") + std::strerror(errno));
  const int one = 1;
  setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof(one));
  if (::bind(fd, reinterpret_cast<sockaddr*>(&sa), sizeof(sa)) != 0 || ::listen(fd, 16) != 0) {
    const std::string err = std::strerror(errno);
    ::close(fd);
    throw std::runtime_error("LcmTcpHub: cannot listen on " + address + ":" + std::to_string(port) +
                             ": " + err);
  }
  socklen_t len = sizeof(sa);
  getsockname(fd, reinterpret_cast<sockaddr*>(&sa), &len);
  port_ = ntohs(sa.sin_port);
  state_->listen_fd = fd;
  thread_ = std::thread([this] { serve(); });
}

LcmTcpHub::~LcmTcpHub() {
  stop_.store(true);
  if (thread_.joinable()) thread_.join();
  for (Client& c : state_->clients) ::close(c.fd);
  ::close(state_->listen_fd);
}

std::string LcmTcpHub::url() const { return "tcpq://" + address_ + ":" + std::to_string(port_); }

void LcmTcpHub::serve() {
  State& st = *state_;
  std::vector<pollfd> fds;
  while (!stop_.load(std::memory_order_relaxed)) {
    fds.clear();
    fds.push_back({st.listen_fd, POLLIN, 0});
    for (const Client& c : st.clients) fds.push_back({c.fd, POLLIN, 0});
    const int r = ::poll(fds.data(), fds.size(), 50);
    if (r <= 0) continue;
    std::vector<int> dropped;
    if (fds[0].revents & POLLIN) {
      const int fd = ::accept(st.listen_fd, nullptr, nullptr);
      if (fd >= 0) {
        const int one = 1;
        setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof(one));
        std::vector<char> hello;
        appendWord(hello, kMagicServer);
        appendWord(hello, kVersion);
        if (writeFully(fd, hello.data(), hello.size())) {
          Client c;
          c.fd = fd;
          st.clients.push_back(std::move(c));
        } else {
          ::close(fd);
        }
      }
    }
    for (std::size_t i = 1; i < fds.size(); ++i) {
      if (!(fds[i].revents & (POLLIN | POLLHUP | POLLERR))) continue;
      Client& c = st.clients[i - 1];
      bool ok = true;
      if (!c.greeted) {
        std::uint32_t magic = 0, version = 0;
        ok = readWord(c.fd, magic) && readWord(c.fd, version) && magic == kMagicClient;
        c.greeted = ok;
      } else {
        std::uint32_t type = 0, channel_len = 0;
        ok = readWord(c.fd, type) && readWord(c.fd, channel_len) && channel_len <= kMaxChannel;
        if (ok) {
          st.channel.resize(channel_len);
          ok = readFully(c.fd, st.channel.data(), channel_len);
        }
        std::string& channel = st.channel_name;                // reused: no allocation per message
        channel.assign(st.channel.data(), st.channel.size());  // (an iterator range would copy)
        if (ok && type == kSubscribe) {
          Subscription sub;
          sub.pattern = channel;
          try {
            sub.re = std::regex(channel);
          } catch (const std::regex_error&) {
            sub.literal = true;
          }
          c.subs.push_back(std::move(sub));
          c.matches.clear();
        } else if (ok && type == kUnsubscribe) {
          for (auto it = c.subs.begin(); it != c.subs.end(); ++it) {
            if (it->pattern == channel) {
              c.subs.erase(it);
              break;
            }
          }
          c.matches.clear();
        } else if (ok && type == kPublish) {
          std::uint32_t data_len = 0;
          ok = readWord(c.fd, data_len) && data_len <= kMaxData;
          if (ok) {
            st.data.resize(data_len);
            ok = readFully(c.fd, st.data.data(), data_len);
          }
          if (ok) {
            st.frame.clear();
            appendWord(st.frame, kPublish);
            appendWord(st.frame, channel_len);
            st.frame.insert(st.frame.end(), st.channel.begin(), st.channel.end());
            appendWord(st.frame, data_len);
            st.frame.insert(st.frame.end(), st.data.begin(), st.data.end());
            for (Client& to : st.clients) {
              if (!to.greeted || !to.wants(channel)) continue;
              if (!writeFully(to.fd, st.frame.data(), st.frame.size())) dropped.push_back(to.fd);
            }
            forwarded_.fetch_add(1, std::memory_order_relaxed);
          }
        } else if (ok) {
          ok = false;  // unknown frame type: the stream cannot be resynchronised
        }
      }
      if (!ok) dropped.push_back(c.fd);
    }
    for (int fd : dropped) {
      for (auto it = st.clients.begin(); it != st.clients.end(); ++it) {
        if (it->fd == fd) {
          ::close(fd);
          st.clients.erase(it);
          break;
        }
      }
    }
    clients_.store(static_cast<int>(st.clients.size()), std::memory_order_relaxed);
  }
}

bool waitForTcpListener(const std::string& address, std::uint16_t port, double timeout_s) {
  sockaddr_in sa{};
  sa.sin_family = AF_INET;
  sa.sin_port = htons(port);
  if (inet_pton(AF_INET, address.c_str(), &sa.sin_addr) != 1) return false;
  const auto deadline =
      std::chrono::steady_clock::now() + std::chrono::duration<double>(std::max(0.0, timeout_s));
  for (;;) {
    const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
    if (fd < 0) return false;
    const bool ok = ::connect(fd, reinterpret_cast<sockaddr*>(&sa), sizeof(sa)) == 0;
    ::close(fd);
    if (ok) return true;
    if (std::chrono::steady_clock::now() >= deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

}  // namespace pedi::transport
