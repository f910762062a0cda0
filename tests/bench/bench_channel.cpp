// Channel round trip: catsim channel vs raw iceoryx vs a Unix socket pair,
// in-process (two threads) and across processes, 64 B to 4 MiB, one run.
//   build/bin/bench_channel [--quick]
// A round trip is ping -> pong -> back. The shared-memory paths hand over a
// chunk (zero copy: only an 8-byte sequence number is written); the socket
// must move every byte both ways.
#include "bus/bus.hpp"

#include <iceoryx_posh/popo/untyped_publisher.hpp>
#include <iceoryx_posh/popo/untyped_subscriber.hpp>
#include <iceoryx_posh/runtime/posh_runtime.hpp>

#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

using namespace catsim::core;
using Clock = std::chrono::steady_clock;
extern char** environ;

namespace {

const std::vector<uint32_t> kSizes{64, 64 * 1024, 1 << 20, 4 << 20};
int roundsFor(uint32_t size, bool quick) {
  int n = size <= 65536 ? 20000 : size <= (1 << 20) ? 3000 : 1000;
  return quick ? n / 20 : n;
}

// --- catsim channels (core/bus: what every plugin's Publisher/Subscriber calls) ---
void catsimPong(Bus& bus, uint32_t size, int rounds, const std::string& tag) {
  auto in = bus.subscribe("/bench/ping" + tag, "bench", 4, 0);
  auto out = bus.advertise("/bench/pong" + tag, "bench", 0);
  for (int i = 0; i < rounds; ++i) {
    const void* p;
    ChunkMeta m;
    while (!in->take(&p, &m)) {
    }
    uint64_t seq;
    std::memcpy(&seq, p, 8);
    in->release(p);
    auto l = out->loan(size);
    while (!l) l = out->loan(size);
    void* q = *l;
    std::memcpy(q, &seq, 8);
    out->publish(q, size, 0);
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
}

double catsimPing(Bus& bus, uint32_t size, int rounds, const std::string& tag) {
  auto out = bus.advertise("/bench/ping" + tag, "bench", 0);
  auto in = bus.subscribe("/bench/pong" + tag, "bench", 4, 0);
  while (!in->connected() || !out->hasSubscribers()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  auto t0 = Clock::now();
  for (int i = 0; i < rounds; ++i) {
    auto l = out->loan(size);
    while (!l) l = out->loan(size);
    void* q = *l;
    uint64_t seq = i;
    std::memcpy(q, &seq, 8);
    out->publish(q, size, 0);
    const void* p;
    ChunkMeta m;
    while (!in->take(&p, &m)) {
    }
    in->release(p);
  }
  return std::chrono::duration<double, std::micro>(Clock::now() - t0).count() / rounds;
}

// --- raw iceoryx: the same ping-pong straight on UntypedPublisher/Subscriber ---
iox::capro::ServiceDescription sd(const std::string& s) {
  return {iox::capro::IdString_t(iox::cxx::TruncateToCapacity, s), "raw", "bench"};
}
void rawPong(uint32_t size, int rounds, const std::string& tag) {
  iox::popo::SubscriberOptions so;
  so.queueCapacity = 4;
  iox::popo::UntypedSubscriber in(sd("/raw/ping" + tag), so);
  iox::popo::UntypedPublisher out(sd("/raw/pong" + tag));
  for (int i = 0; i < rounds; ++i) {
    iox::cxx::expected<const void*, iox::popo::ChunkReceiveResult> r = in.take();
    while (r.has_error()) r = in.take();
    uint64_t seq;
    std::memcpy(&seq, r.value(), 8);
    in.release(r.value());
    auto l = out.loan(size);
    while (l.has_error()) l = out.loan(size);
    std::memcpy(l.value(), &seq, 8);
    out.publish(l.value());
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
}
double rawPing(uint32_t size, int rounds, const std::string& tag) {
  iox::popo::UntypedPublisher out(sd("/raw/ping" + tag));
  iox::popo::SubscriberOptions so;
  so.queueCapacity = 4;
  iox::popo::UntypedSubscriber in(sd("/raw/pong" + tag), so);
  while (in.getSubscriptionState() != iox::SubscribeState::SUBSCRIBED || !out.hasSubscribers())
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  auto t0 = Clock::now();
  for (int i = 0; i < rounds; ++i) {
    auto l = out.loan(size);
    while (l.has_error()) l = out.loan(size);
    uint64_t seq = i;
    std::memcpy(l.value(), &seq, 8);
    out.publish(l.value());
    auto r = in.take();
    while (r.has_error()) r = in.take();
    in.release(r.value());
  }
  return std::chrono::duration<double, std::micro>(Clock::now() - t0).count() / rounds;
}

// --- Unix socket pair: every byte crosses the kernel twice per round trip ---
void sockMove(int fd, char* buf, size_t n, bool send) {
  size_t done = 0;
  while (done < n) {
    ssize_t k = send ? ::write(fd, buf + done, n - done) : ::read(fd, buf + done, n - done);
    if (k <= 0) return;
    done += static_cast<size_t>(k);
  }
}
void sockPong(int fd, uint32_t size, int rounds) {
  std::vector<char> buf(size);
  for (int i = 0; i < rounds; ++i) {
    sockMove(fd, buf.data(), size, false);
    sockMove(fd, buf.data(), size, true);
  }
}
double sockPing(int fd, uint32_t size, int rounds) {
  std::vector<char> buf(size, 'x');
  auto t0 = Clock::now();
  for (int i = 0; i < rounds; ++i) {
    sockMove(fd, buf.data(), size, true);
    sockMove(fd, buf.data(), size, false);
  }
  return std::chrono::duration<double, std::micro>(Clock::now() - t0).count() / rounds;
}

PoolPlan benchPools() {
  PoolPlan p;
  p.pools = {{256, 256}, {128 * 1024, 64}, {2 << 20, 24}, {8 << 20, 12}};
  for (auto& [s, c] : p.pools) p.bytes += uint64_t{s} * c;
  return p;
}

pid_t spawnSelf(const char* self, std::vector<std::string> args) {
  std::vector<char*> a{const_cast<char*>(self)};
  for (auto& s : args) a.push_back(s.data());
  a.push_back(nullptr);
  pid_t pid;
  posix_spawn(&pid, self, nullptr, nullptr, a.data(), environ);
  return pid;
}

}  // namespace

int main(int argc, char** argv) {
  // child: the pong side of a cross-process run
  if (argc >= 5 && std::string(argv[1]) == "--pong") {
    std::string kind = argv[2];
    uint32_t size = std::stoul(argv[3]);
    int rounds = std::stoi(argv[4]);
    if (kind == "sock") {
      sockPong(std::stoi(argv[5]), size, rounds);
      return 0;
    }
    auto bus = Bus::attach("bench_pong_" + std::to_string(::getpid()));
    if (kind == "catsim")
      catsimPong(*bus, size, rounds, "x" + std::to_string(size));
    else
      rawPong(size, rounds, "x" + std::to_string(size));
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    return 0;
  }
  bool quick = argc > 1 && std::string(argv[1]) == "--quick";
  auto bus = Bus::embedded(benchPools(), "bench_channel");
  std::printf("channel round trip, microseconds (lower is better); ratios from this run\n");
  std::printf("%-9s %-8s %10s %10s %10s %14s %16s\n", "where", "size", "catsim", "iceoryx", "socket", "catsim/iceoryx",
              "socket/catsim");
  for (bool cross : {false, true}) {
    for (uint32_t size : kSizes) {
      int rounds = roundsFor(size, quick);
      std::string tag = (cross ? "x" : "i") + std::to_string(size);
      double c, r, s;
      if (!cross) {
        std::thread t1([&] { catsimPong(*bus, size, rounds, tag); });
        c = catsimPing(*bus, size, rounds, tag);
        t1.join();
        std::thread t2([&] { rawPong(size, rounds, tag); });
        r = rawPing(size, rounds, tag);
        t2.join();
        int sv[2];
        ::socketpair(AF_UNIX, SOCK_STREAM, 0, sv);
        std::thread t3([&] { sockPong(sv[1], size, rounds); });
        s = sockPing(sv[0], size, rounds);
        t3.join();
        ::close(sv[0]);
        ::close(sv[1]);
      } else {
        pid_t p1 = spawnSelf(argv[0], {"--pong", "catsim", std::to_string(size), std::to_string(rounds)});
        c = catsimPing(*bus, size, rounds, tag);
        ::waitpid(p1, nullptr, 0);
        pid_t p2 = spawnSelf(argv[0], {"--pong", "raw", std::to_string(size), std::to_string(rounds)});
        r = rawPing(size, rounds, tag);
        ::waitpid(p2, nullptr, 0);
        int sv[2];
        ::socketpair(AF_UNIX, SOCK_STREAM, 0, sv);
        pid_t p3 =
            spawnSelf(argv[0], {"--pong", "sock", std::to_string(size), std::to_string(rounds), std::to_string(sv[1])});
        s = sockPing(sv[0], size, rounds);
        ::waitpid(p3, nullptr, 0);
        ::close(sv[0]);
        ::close(sv[1]);
      }
      std::printf("%-9s %-8s %10.2f %10.2f %10.2f %14.2f %16.1f\n", cross ? "processes" : "threads",
                  size < 1024        ? (std::to_string(size) + " B").c_str()
                  : size < (1 << 20) ? (std::to_string(size >> 10) + " KiB").c_str()
                                     : (std::to_string(size >> 20) + " MiB").c_str(),
                  c, r, s, c / r, s / c);
      std::fflush(stdout);
    }
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(1600));  // let the broker reap the pong processes
  return 0;
}
