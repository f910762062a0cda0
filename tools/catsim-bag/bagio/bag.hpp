// ROS 1 bag files (format 2.0): one writer and one reader shared by the
// recorder plugin and catsim-bag. Layout: see shared/reference/rosbag-v2.md.
#pragma once

#include <cstdint>
#include <cstdio>
#include <functional>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <catsim/msg/core.hpp>

namespace catsim::bag {

enum class Compression { kNone, kBz2, kLz4 };
/// "none", "bz2", "lz4" -> Compression; throws BagError otherwise
Compression parseCompression(const std::string& s);
const char* compressionName(Compression c);

/// a bad or unreadable bag; what() is one line naming the file
class BagError : public std::runtime_error {
 public:
  explicit BagError(const std::string& s) : std::runtime_error(s) {}
};

struct Connection {
  uint32_t id{0};
  std::string topic, type, md5, definition, callerid;
  bool latching{false};
};

struct WriterOptions {
  Compression compression{Compression::kNone};
  size_t chunk_threshold{768 * 1024};  // bytes of uncompressed chunk before it is written
  bool sync{false};                    // fsync at close (the data is on the disk when close returns)
};

/// Writes FILE.active while recording and renames it to FILE when closed, so an
/// interrupted recording never looks complete (catsim-bag reindex recovers it).
class Writer {
 public:
  Writer(const std::string& path, WriterOptions options = {});
  ~Writer();  // closes
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;

  /// a connection for a topic (call once per topic and type)
  uint32_t addConnection(const std::string& topic, const std::string& type, const std::string& md5,
                         const std::string& definition, const std::string& callerid = "", bool latching = false);
  /// one ROS 1 serialised message at `time_ns` (record time)
  void write(uint32_t conn, int64_t time_ns, const void* data, size_t size);
  /// finishes the chunk, writes the index, rewrites the header, renames; idempotent
  void close();
  [[nodiscard]] uint64_t bytesWritten() const { return pos_; }
  [[nodiscard]] uint64_t messages() const { return messages_; }
  [[nodiscard]] const std::string& path() const { return path_; }

 private:
  struct IndexEntry {
    int64_t time_ns;
    uint32_t offset;
  };
  struct ChunkInfo {
    uint64_t pos;
    int64_t start_ns, end_ns;
    std::map<uint32_t, uint32_t> counts;  // filled from chunk_index_ when the chunk closes
  };
  void put(const void* p, size_t n);
  void finishChunk();
  std::string path_, active_;
  WriterOptions opt_;
  std::FILE* f_{nullptr};
  uint64_t pos_{0}, messages_{0};
  std::vector<Connection> conns_;
  std::vector<bool> conn_in_bag_;
  std::string chunk_;  // uncompressed chunk being filled (capacity kept across chunks)
  std::vector<std::vector<IndexEntry>> chunk_index_;  // by connection id (ids are dense)
  ChunkInfo cur_{};
  std::vector<ChunkInfo> chunks_;
  bool closed_{false};
};

/// one message as read back
struct Message {
  const Connection* conn;
  int64_t time_ns;
  std::string data;  // ROS 1 serialised
};

struct BagInfo {
  std::string path;
  uint64_t size{0};
  int64_t start_ns{0}, end_ns{0};
  uint64_t messages{0};
  uint32_t chunks{0};
  std::map<std::string, uint64_t> compression_chunks;  // compression -> chunk count
  uint64_t compressed_bytes{0}, uncompressed_bytes{0};
  std::vector<Connection> connections;
  std::map<uint32_t, uint64_t> counts;  // conn id -> messages
};

/// Reads an indexed bag. Every length and offset is bounds-checked: a damaged
/// bag gives a BagError naming what is wrong, never a crash.
class Reader {
 public:
  explicit Reader(const std::string& path);
  [[nodiscard]] const BagInfo& info() const { return info_; }
  /// every message (of the given topics, or all), in time order
  void forEach(const std::function<void(const Message&)>& fn, const std::vector<std::string>& topics = {});

 private:
  std::string path_, bytes_;
  BagInfo info_;
  struct Chunk {
    uint64_t pos;
    int64_t start_ns, end_ns;
  };
  std::vector<Chunk> chunk_list_;
  std::map<uint32_t, Connection> conns_;
};

/// decodes a message read from a bag into `buf` (chunk layout) as type `t`;
/// throws BagError naming the bag and topic when the bytes do not fit the type
const void* decode(const msg::TypeInfo& t, const Message& m, std::vector<uint64_t>& buf, const std::string& bag);

/// rebuilds the index of a bag whose writer died (FILE.active or an unindexed
/// FILE) into `out`, keeping every complete chunk; returns the messages kept
uint64_t reindex(const std::string& in, const std::string& out);

}  // namespace catsim::bag
