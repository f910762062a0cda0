// Recording throughput, one run:
//  1. a 22-car ring run (1 ms, every per-vehicle topic) with and without record: all
//     -> the host's real-time factor, and the bag it writes;
//  2. that bag's message stream through bag::Writer vs plain write() of the same bytes;
//  3. raw 1 MiB messages through bag::Writer vs plain write().
//   build/bin/bench_record [--quick]
#include <catsim/bag/bag.hpp>
#include "host/host.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

using namespace catsim;
using Clock = std::chrono::steady_clock;
namespace fs = std::filesystem;

namespace {

std::string ringScenario(int n, const std::string& record) {
  double c = 260, r = c / (2 * M_PI), steer = std::atan(2.6 / r);
  std::string s = "step: 0.001\nvehicles:\n";
  for (int i = 0; i < n; ++i) {
    double th = 2 * M_PI * i / n;
    s += "  - {robot: car" + std::to_string(i) + ", X: " + std::to_string(r * std::cos(th)) +
         ", Y: " + std::to_string(r * std::sin(th)) +
         ", yaw: " + std::to_string(std::remainder(th + M_PI / 2, 2 * M_PI)) +
         ", speed: 8, cmd_speed: 8, cmd_steer: " + std::to_string(steer) + "}\n";
  }
  s += "plugins:\n  - {plugin: physics_bullet, params: {world: ring}}\n";
  if (!record.empty()) s += "record: {file: \"" + record + "\"}\n";
  return s;
}

double hostRtf(const fs::path& file, double sim_s) {
  core::Scenario sc = core::loadScenario(file.string(), {});
  core::HostOptions opt;
  opt.quiet = true;
  core::Host h(std::move(sc), opt);
  h.setup();
  auto t0 = Clock::now();
  h.run(static_cast<uint64_t>(sim_s * 1000));
  double rtf = sim_s / std::chrono::duration<double>(Clock::now() - t0).count();
  h.shutdown();
  return rtf;
}

/// plain write() of `total` bytes in 768 KiB blocks, as the bag writer's chunks land
double plainWrite(const fs::path& p, uint64_t total, bool sync = false) {
  std::string block(768 * 1024, 'x');
  auto t0 = Clock::now();
  int fd = ::open(p.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  for (uint64_t done = 0; done < total;) {
    size_t n = static_cast<size_t>(std::min<uint64_t>(block.size(), total - done));
    if (::write(fd, block.data(), n) != static_cast<ssize_t>(n)) break;
    done += n;
  }
  if (sync) ::fsync(fd);
  ::close(fd);
  double s = std::chrono::duration<double>(Clock::now() - t0).count();
  fs::remove(p);
  return static_cast<double>(total) / s / 1e6;
}

}  // namespace

int main(int argc, char** argv) {
  bool quick = argc > 1 && std::string(argv[1]) == "--quick";
  ::setenv("CATSIM_PLUGIN_PATH", CATSIM_PLUGIN_DIR, 1);
  fs::path dir = fs::temp_directory_path() / ("bench_record_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  double sim_s = quick ? 0.5 : 5;
  {
    std::ofstream(dir / "plain.yaml") << ringScenario(22, "");
    std::ofstream(dir / "rec.yaml") << ringScenario(22, (dir / "ring.bag").string());
  }
  double plain_rtf = 0, rec_rtf = 0;
  for (int rep = 0; rep < (quick ? 1 : 2); ++rep) {  // best of two: the machine is shared
    plain_rtf = std::max(plain_rtf, hostRtf(dir / "plain.yaml", sim_s));
    rec_rtf = std::max(rec_rtf, hostRtf(dir / "rec.yaml", sim_s));
  }
  bag::Reader ring((dir / "ring.bag").string());
  std::printf("recording, one run\n");
  std::printf(
      "  22 cars on the ring, 1 ms, every topic recorded: host %.1fx real time vs %.1fx without (%.1f %% slower)\n",
      rec_rtf, plain_rtf, (1 - rec_rtf / plain_rtf) * 100);
  std::printf("  bag: %.1f MB, %llu messages for %.1f s of sim time\n", static_cast<double>(ring.info().size) / 1e6,
              static_cast<unsigned long long>(ring.info().messages), sim_s);

  // the writer alone, on the same message stream, and raw 1 MiB messages; against plain
  // write() of the same bytes, to the page cache and (fsync at close) to the disk
  std::vector<bag::Message> msgs;
  ring.forEach([&](const bag::Message& m) { msgs.push_back(m); });
  std::string payload(1 << 20, 'p');
  int n_big = quick ? 20 : 200;
  for (bool sync : {false, true}) {
    for (int kind = 0; kind < 2; ++kind) {
      bag::WriterOptions wo;
      wo.sync = sync;
      auto t0 = Clock::now();
      uint64_t bytes = 0;
      {
        bag::Writer w((dir / "again.bag").string(), wo);
        if (kind == 0) {
          std::map<const bag::Connection*, uint32_t> conns;
          for (auto& m : msgs) {
            auto it = conns.find(m.conn);
            if (it == conns.end())
              it = conns.emplace(m.conn, w.addConnection(m.conn->topic, m.conn->type, m.conn->md5, m.conn->definition))
                       .first;
            w.write(it->second, m.time_ns, m.data.data(), m.data.size());
          }
        } else {
          uint32_t c = w.addConnection("/big", "sensor_msgs/Image", "060021388200f6f0f447d0fcd9c64743", "uint8[] data");
          for (int i = 0; i < n_big; ++i) w.write(c, i * 1000000LL, payload.data(), payload.size());
        }
        w.close();
        bytes = w.bytesWritten();
      }
      double writer_mb = static_cast<double>(bytes) / std::chrono::duration<double>(Clock::now() - t0).count() / 1e6;
      double plain_mb = plainWrite(dir / "plain.bin", bytes, sync);
      // the same bytes, read from where the messages lie and gathered into blocks, as a
      // minimal writer would: a hot block rewritten is cheaper than 17 k scattered messages
      double gathered_mb = 0;
      if (kind == 0) {
        auto g0 = Clock::now();
        int fd = ::open((dir / "gathered.bin").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        std::string block;
        block.reserve(800 * 1024);
        uint64_t total = 0;
        for (auto& m : msgs) {
          block.append(m.data);
          if (block.size() >= 768 * 1024) {
            total += static_cast<uint64_t>(::write(fd, block.data(), block.size()));
            block.clear();
          }
        }
        total += static_cast<uint64_t>(::write(fd, block.data(), block.size()));
        if (sync) ::fsync(fd);
        ::close(fd);
        gathered_mb = static_cast<double>(total) / std::chrono::duration<double>(Clock::now() - g0).count() / 1e6;
        fs::remove(dir / "gathered.bin");
      }
      std::printf("  %-34s %-10s writer %6.0f MB/s, plain write %6.0f MB/s, ratio %.2f",
                  kind == 0 ? "the ring run's messages (small)," : "raw 1 MiB messages,",
                  sync ? "to disk:" : "cached:", writer_mb, plain_mb, writer_mb / plain_mb);
      if (kind == 0)
        std::printf("; gathered from the messages %6.0f MB/s, ratio %.2f", gathered_mb, writer_mb / gathered_mb);
      std::printf("\n");
      fs::remove(dir / "again.bag");
    }
  }
  fs::remove_all(dir);
  return 0;
}
