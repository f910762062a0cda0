// ROS 1 bag files (format 2.0): a writer and a reader, shared by the recorder
// plugin, catsim-bag and catsim-plot, and installed as catsim::bag for third
// parties. Layout: chunked records with per-chunk indexes, connection and
// chunk-info index at the end, as rosbag writes them (none / bz2 / lz4).
//
//   catsim::bag::Writer w("run.bag");               // writes run.bag.active, renamed when closed
//   auto c = w.addConnection("/ego/vel", type.name, type.md5, type.definition);
//   w.write(c, time_ns, bytes.data(), bytes.size()); // ROS 1 serialised (catsim/msg/wire.hpp)
//   w.close();
//
//   catsim::bag::Reader r("run.bag");
//   r.forEach([](const catsim::bag::Message& m) { ... m.conn->topic, m.time_ns, m.data ... });
#pragma once

#include <catsim/error.hpp>
#include <catsim/msg/core.hpp>

#include <cstdint>
#include <cstdio>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace catsim::bag {

enum class Compression { kNone, kBz2, kLz4 };
/// "none", "bz2", "lz4" -> Compression; throws catsim::Error otherwise
Compression parseCompression(const std::string& s);
const char* compressionName(Compression c);

struct Connection {
  uint32_t id{0};
  std::string topic, type, md5, definition, callerid;
  bool latching{false};
};

/// Where a Writer's bytes go (as mcap's IWritable): appended, with one patch of
/// the file header at the end. Errors throw catsim::Error naming the sink.
class Sink {
 public:
  virtual ~Sink() = default;
  /// appends n bytes
  virtual void write(const void* p, size_t n) = 0;
  /// overwrites n bytes at `pos` (< what was written so far)
  virtual void writeAt(uint64_t pos, const void* p, size_t n) = 0;
  /// a chunk is complete: make it survive a killed process
  virtual void flush() {}
  /// everything is written: commit it (a file sink renames FILE.active to FILE)
  virtual void close() {}
  /// nothing written counts: drop it (a file sink removes FILE.active, FILE stays as it was)
  virtual void abandon() {}
  /// the name errors use (the file, "memory")
  [[nodiscard]] virtual std::string name() const = 0;
};

/// Writes FILE.active and renames it to FILE when closed, so an interrupted
/// recording never looks complete (catsim-bag reindex recovers it).
class FileSink : public Sink {
 public:
  /// `sync`: fsync at close (the data is on the disk when close returns)
  explicit FileSink(const std::string& path, bool sync = false);
  ~FileSink() override;
  void write(const void* p, size_t n) override;
  void writeAt(uint64_t pos, const void* p, size_t n) override;
  void flush() override;
  void close() override;
  void abandon() override;
  [[nodiscard]] std::string name() const override { return path_; }

 private:
  std::string path_, active_;
  bool sync_;
  std::FILE* f_{nullptr};
};

/// Keeps the bag in memory (for tests, or to send it somewhere).
class MemorySink : public Sink {
 public:
  void write(const void* p, size_t n) override { bytes_.append(static_cast<const char*>(p), n); }
  void writeAt(uint64_t pos, const void* p, size_t n) override;
  [[nodiscard]] std::string name() const override { return "memory"; }
  [[nodiscard]] const std::string& bytes() const { return bytes_; }

 private:
  std::string bytes_;
};

struct WriterOptions {
  Compression compression{Compression::kNone};
  size_t chunk_threshold{768 * 1024};  ///< bytes of uncompressed chunk before it is written
  /// record time a chunk may span before it is written (0: by size alone), so a killed
  /// writer loses at most this much: reindex recovers every finished chunk
  int64_t chunk_duration_ns{1000000000};
  bool sync{false};  ///< FileSink: fsync at close
};

/// Writes a bag into a Sink.
class Writer {
 public:
  /// a bag file (FILE.active until closed)
  explicit Writer(const std::string& path, WriterOptions options = {});
  /// a bag into any sink
  Writer(std::unique_ptr<Sink> sink, WriterOptions options = {});
  ~Writer();  // closes (errors are lost: call close() to see them)
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;

  /// a connection for a topic (call once per topic and type)
  uint32_t addConnection(const std::string& topic, const std::string& type, const std::string& md5,
                         const std::string& definition, const std::string& callerid = "", bool latching = false);
  /// one ROS 1 serialised message at `time_ns` (record time)
  void write(uint32_t conn, int64_t time_ns, const void* data, size_t size);
  /// finishes the open chunk now (it reaches the sink, so a killed writer keeps it)
  void finishChunk();
  /// finishes the open chunk when it began chunk_duration_ns or more before `now_ns`
  void finishChunkOlderThan(int64_t now_ns);
  /// true while a chunk is open (messages written since the last finished chunk)
  [[nodiscard]] bool chunkOpen() const { return !chunk_.empty(); }
  /// finishes the chunk, writes the index, rewrites the header, commits the sink; idempotent
  void close();
  /// drops the bag instead of committing it (Sink::abandon); idempotent, and close() after
  /// it does nothing
  void abandon();
  [[nodiscard]] uint64_t bytesWritten() const { return pos_; }
  [[nodiscard]] uint64_t messages() const { return messages_; }
  [[nodiscard]] std::string name() const { return sink_->name(); }
  [[nodiscard]] Sink& sink() { return *sink_; }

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
  std::unique_ptr<Sink> sink_;
  WriterOptions opt_;
  uint64_t pos_{0}, messages_{0};
  std::vector<Connection> conns_;
  std::vector<bool> conn_in_bag_;
  std::string chunk_;                                 // uncompressed chunk being filled (capacity kept across chunks)
  std::vector<std::vector<IndexEntry>> chunk_index_;  // by connection id (ids are dense)
  ChunkInfo cur_{};
  std::vector<ChunkInfo> chunks_;
  bool closed_{false};
};

/// one message as read back
struct Message {
  const Connection* conn;
  int64_t time_ns;
  std::string data;  ///< ROS 1 serialised
};

struct BagInfo {
  std::string path;
  uint64_t size{0};
  int64_t start_ns{0}, end_ns{0};
  uint64_t messages{0};
  uint32_t chunks{0};
  std::map<std::string, uint64_t> compression_chunks;  ///< compression -> chunk count
  uint64_t compressed_bytes{0}, uncompressed_bytes{0};
  std::vector<Connection> connections;
  std::map<uint32_t, uint64_t> counts;  ///< conn id -> messages
};

/// Reads an indexed bag. Every length and offset is bounds-checked: a damaged
/// bag gives a catsim::Error naming the bag and what is wrong, never a crash.
class Reader {
 public:
  /// a bag file
  explicit Reader(const std::string& path);
  /// a bag held in memory; `name` is what errors call it
  static Reader fromBytes(std::string bytes, const std::string& name);
  [[nodiscard]] const BagInfo& info() const { return info_; }
  /// every message (of the given topics, or all), in time order. A message whose record
  /// time lies outside its chunk's range in the index (a damaged bag) is skipped and counted
  void forEach(const std::function<void(const Message&)>& fn, const std::vector<std::string>& topics = {});
  /// messages the last forEach skipped because their record time disagreed with the index
  [[nodiscard]] uint64_t skipped() const { return skipped_; }

 private:
  Reader() = default;
  void parse();
  std::string path_, bytes_;
  BagInfo info_;
  struct Chunk {
    uint64_t pos;
    int64_t start_ns, end_ns;
  };
  std::vector<Chunk> chunk_list_;
  std::map<uint32_t, Connection> conns_;
  uint64_t skipped_{0};
};

/// decodes a message read from a bag into `buf` (chunk layout) as type `t`;
/// throws catsim::Error naming the bag and topic when the bytes do not fit the type
const void* decode(const msg::TypeInfo& t, const Message& m, std::vector<uint64_t>& buf, const std::string& bag);

/// rebuilds the index of a bag whose writer died (FILE.active or an unindexed
/// FILE) into `out`, keeping every complete chunk; returns the messages kept
uint64_t reindex(const std::string& in, const std::string& out);

/// bagpy's file name for a topic's CSV: "/ego/vel" -> "ego-vel.csv"
std::string csvName(const std::string& topic);

struct CsvExport {
  std::vector<std::string> files;  // written, one per topic
  uint64_t skipped{0};             // messages a damaged index left out
};

/// how a CSV lays out a message
enum class CsvStyle {
  /// bagpy 0.5's `message_by_topic` exactly: the columns of a topic's first message, a
  /// top-level numeric array split into name_0..N, every other array one column of its Python
  /// text (`pose.covariance` -> "(0.0, ...)"), Time = secs + nsecs * 1e-9, CRLF line ends
  kBagpy,
  /// every number its own column (`pose.covariance_0`, `poses_3.pose.position.x`), the union
  /// of every message's columns, LF line ends
  kFlat,
};

/// "bagpy" or "flat"; nullopt for anything else
std::optional<CsvStyle> csvStyleFromName(std::string_view name);

/// CSV tables built message by message, one per topic (what exportCsv and a recorder's
/// csv: share): add() each message in the bag's order, then write() the files.
class CsvTables {
 public:
  explicit CsvTables(CsvStyle style);
  ~CsvTables();
  CsvTables(const CsvTables&) = delete;
  CsvTables& operator=(const CsvTables&) = delete;
  /// a topic's table; returns the handle add() takes
  size_t topic(const std::string& name, const msg::TypeInfo& type);
  /// one message of a topic in chunk layout, recorded at `time_ns`
  void add(size_t topic, int64_t time_ns, const void* msg);
  /// one CSV per topic with messages in `dir` (created), each written beside its name and
  /// renamed when whole; returns their paths. Throws catsim::Error naming the folder or file
  [[nodiscard]] std::vector<std::string> write(const std::string& dir) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// CSV tables built on a thread of their own from ROS 1 bytes (a recorder's, as it writes
/// them into its bag): the run goes on while the rows are made, and the files are ready
/// when it ends.
class CsvBuilder {
 public:
  explicit CsvBuilder(CsvStyle style);
  ~CsvBuilder();  ///< stops the thread; writes nothing
  CsvBuilder(const CsvBuilder&) = delete;
  CsvBuilder& operator=(const CsvBuilder&) = delete;
  /// a topic's table, before the first add(); returns the handle add() takes
  size_t topic(const std::string& name, const msg::TypeInfo& type);
  /// one message (ROS 1 bytes) recorded at `time_ns`: queued, decoded on the builder's thread
  void add(size_t topic, int64_t time_ns, std::string_view wire);
  /// waits for every queued message, then writes the files (CsvTables::write). Throws
  /// catsim::Error for a malformed message (naming `source` and the topic) or a file it
  /// cannot write
  std::vector<std::string> finish(const std::string& dir, const std::string& source);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// one CSV per topic of the bag (or of `topics`) in `dir`, laid out as `style` says; each
/// file appears whole or not at all. Throws catsim::Error naming the bag or file
CsvExport exportCsv(const std::string& bag, const std::string& dir, const std::vector<std::string>& topics = {},
                    CsvStyle style = CsvStyle::kBagpy);

}  // namespace catsim::bag
