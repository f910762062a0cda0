#include <catsim/bag/bag.hpp>

#include <catsim/files.hpp>
#include <catsim/msg/wire.hpp>
#include <catsim/strings.hpp>

#include <bzlib.h>
#include <lz4frame.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace catsim::bag {

namespace {

constexpr char kMagic[] = "#ROSBAG V2.0\n";
constexpr size_t kMagicLen = 13;
constexpr size_t kFileHeaderLength = 4096;
constexpr uint8_t kOpMsgData = 0x02, kOpFileHeader = 0x03, kOpIndexData = 0x04, kOpChunk = 0x05, kOpChunkInfo = 0x06,
                  kOpConnection = 0x07;

std::string u8(uint8_t v) {
  return std::string(1, static_cast<char>(v));
}
std::string u32(uint32_t v) {
  return std::string(reinterpret_cast<const char*>(&v), 4);
}
std::string u64(uint64_t v) {
  return std::string(reinterpret_cast<const char*>(&v), 8);
}
std::string rtime(int64_t ns) {
  if (ns < 0) ns = 0;
  return u32(static_cast<uint32_t>(ns / 1000000000)) + u32(static_cast<uint32_t>(ns % 1000000000));
}

/// a header: the fields, then its length prefix
std::string header(const std::vector<std::pair<std::string, std::string>>& fields) {
  std::string h;
  for (auto& [k, v] : fields) h += u32(static_cast<uint32_t>(k.size() + 1 + v.size())) + k + "=" + v;
  return u32(static_cast<uint32_t>(h.size())) + h;
}
std::string record(const std::vector<std::pair<std::string, std::string>>& fields, const std::string& data) {
  return header(fields) + u32(static_cast<uint32_t>(data.size())) + data;
}
std::string connectionRecord(const Connection& c) {
  std::vector<std::pair<std::string, std::string>> inner{
      {"topic", c.topic}, {"type", c.type}, {"md5sum", c.md5}, {"message_definition", c.definition}};
  if (!c.callerid.empty()) inner.emplace_back("callerid", c.callerid);
  if (c.latching) inner.emplace_back("latching", "1");
  std::string data = header(inner).substr(4);  // the second header block, sized as the record's data
  return record({{"op", u8(kOpConnection)}, {"topic", c.topic}, {"conn", u32(c.id)}}, data);
}

std::string compress(Compression c, const std::string& in) {
  if (c == Compression::kNone) return in;
  if (c == Compression::kBz2) {
    unsigned int cap = static_cast<unsigned int>(in.size() + in.size() / 100 + 600);
    std::string out(cap, '\0');
    int rc = BZ2_bzBuffToBuffCompress(out.data(), &cap, const_cast<char*>(in.data()),
                                      static_cast<unsigned int>(in.size()), 9, 0, 30);
    if (rc != BZ_OK) throw Error("bz2 compression failed (" + std::to_string(rc) + ")");
    out.resize(cap);
    return out;
  }
  // the LZ4 frame rosbag's roslz4 writes: independent 1 MiB blocks, content checksum
  LZ4F_preferences_t prefs{};
  prefs.frameInfo.blockSizeID = LZ4F_max1MB;
  prefs.frameInfo.blockMode = LZ4F_blockIndependent;
  prefs.frameInfo.contentChecksumFlag = LZ4F_contentChecksumEnabled;
  std::string out(LZ4F_compressFrameBound(in.size(), &prefs), '\0');
  size_t n = LZ4F_compressFrame(out.data(), out.size(), in.data(), in.size(), &prefs);
  if (LZ4F_isError(n)) throw Error(std::string("lz4 compression failed: ") + LZ4F_getErrorName(n));
  out.resize(n);
  return out;
}

/// the records of a chunk's bytes so far, from `pos`: each complete one must have a header of
/// fields with an op and lengths that fit the chunk's size, so a chunk of garbage that expands
/// (a decompression bomb) is refused after its first step, not after gigabytes
void checkChunkRecords(const std::string& data, size_t produced, size_t size, size_t& pos, const std::string& where) {
  while (produced - pos >= 4) {
    uint32_t hlen;
    std::memcpy(&hlen, data.data() + pos, 4);
    if (hlen < 4 || hlen > size - pos - 4) throw Error(where + ": a record in the chunk has a bad header length");
    if (produced - pos - 4 < hlen + 4) return;  // the rest has not come yet
    uint32_t dlen;
    std::memcpy(&dlen, data.data() + pos + 4 + hlen, 4);
    if (dlen > size - pos - 8 - hlen) throw Error(where + ": a record in the chunk overruns the chunk's size");
    // the header's first field must be a name=value; its fields are checked when read
    uint32_t flen;
    std::memcpy(&flen, data.data() + pos + 4, 4);
    if (flen > hlen - 4 || std::memchr(data.data() + pos + 8, '=', flen) == nullptr)
      throw Error(where + ": a record in the chunk has no header fields");
    if (produced - pos < size_t{8} + hlen + dlen) return;
    pos += size_t{8} + hlen + dlen;
  }
}

std::string decompress(const std::string& kind, const char* p, size_t n, size_t size, const std::string& where) {
  if (kind == "none") {
    if (n != size) throw Error(where + ": chunk size " + std::to_string(size) + " != its data " + std::to_string(n));
    return std::string(p, n);
  }
  if (kind != "bz2" && kind != "lz4") throw Error(where + ": unknown compression '" + kind + "'");
  if (size > (size_t{1} << 31)) throw Error(where + ": chunk claims " + std::to_string(size) + " bytes");
  // in steps that double (64 KiB first), never past the size the header gives plus one byte:
  // a chunk that holds less or more than it says is found as soon as it shows
  std::string out;
  size_t produced = 0, checked = 0, step = 64 * 1024;
  auto grow = [&] {
    size_t want = std::min(size + 1, produced + step);
    step *= 2;
    out.resize(want);
    return want - produced;
  };
  auto expanded = [&] {
    throw Error(where + ": the chunk expands past the " + std::to_string(size) + " bytes its header gives");
  };
  if (kind == "bz2") {
    bz_stream z{};
    if (BZ2_bzDecompressInit(&z, 0, 0) != BZ_OK) throw Error(where + ": bz2: cannot start");
    z.next_in = const_cast<char*>(p);
    z.avail_in = static_cast<unsigned int>(n);
    int rc = BZ_OK;
    try {
      while (rc == BZ_OK) {
        size_t room = grow();
        z.next_out = out.data() + produced;
        z.avail_out = static_cast<unsigned int>(room);
        rc = BZ2_bzDecompress(&z);
        produced += room - z.avail_out;
        if (produced > size) expanded();
        if (rc != BZ_OK && rc != BZ_STREAM_END) throw Error(where + ": corrupt bz2 chunk");
        checkChunkRecords(out, produced, size, checked, where);
        if (rc == BZ_OK && z.avail_in == 0 && z.avail_out > 0) throw Error(where + ": corrupt bz2 chunk (cut off)");
      }
    } catch (...) {
      BZ2_bzDecompressEnd(&z);
      throw;
    }
    BZ2_bzDecompressEnd(&z);
  } else {
    LZ4F_dctx* d = nullptr;
    if (LZ4F_isError(LZ4F_createDecompressionContext(&d, LZ4F_VERSION))) throw Error("lz4: no context");
    size_t used = 0;
    try {
      for (;;) {
        size_t room = grow();
        size_t dst = room, src = n - used;
        size_t rc = LZ4F_decompress(d, out.data() + produced, &dst, p + used, &src, nullptr);
        if (LZ4F_isError(rc)) throw Error(where + ": corrupt lz4 chunk");
        produced += dst;
        used += src;
        if (produced > size) expanded();
        checkChunkRecords(out, produced, size, checked, where);
        if (rc == 0) break;  // the frame is complete
        if (used >= n && dst == 0) throw Error(where + ": corrupt lz4 chunk (cut off)");
      }
    } catch (...) {
      LZ4F_freeDecompressionContext(d);
      throw;
    }
    LZ4F_freeDecompressionContext(d);
  }
  if (produced != size)
    throw Error(where + ": the chunk holds " + std::to_string(produced) + " bytes, its header gives " +
                std::to_string(size));
  out.resize(size);
  return out;
}

/// bounds-checked parsing of records
struct Cursor {
  const char* p;
  size_t n, pos;
  const std::string* where;
  [[noreturn]] void fail(const std::string& why) const {
    throw Error(*where + ": " + why + " at byte " + std::to_string(pos));
  }
  uint32_t u32at() {
    if (n - pos < 4) fail("truncated record");
    uint32_t v;
    std::memcpy(&v, p + pos, 4);
    pos += 4;
    return v;
  }
  std::string bytes(size_t k) {
    if (n - pos < k) fail("truncated record (needs " + std::to_string(k) + " bytes)");
    std::string s(p + pos, k);
    pos += k;
    return s;
  }
};

using Fields = std::map<std::string, std::string>;

Fields parseFields(const std::string& h, const std::string& where) {
  Fields f;
  size_t i = 0;
  while (i < h.size()) {
    if (h.size() - i < 4) throw Error(where + ": malformed header");
    uint32_t len;
    std::memcpy(&len, h.data() + i, 4);
    i += 4;
    if (len > h.size() - i) throw Error(where + ": header field overruns its header");
    std::string field = h.substr(i, len);
    i += len;
    auto eq = field.find('=');
    if (eq == std::string::npos) throw Error(where + ": header field without '='");
    f[field.substr(0, eq)] = field.substr(eq + 1);
  }
  return f;
}

struct Rec {
  Fields fields;
  std::string data;
  size_t start;
};

Rec readRecord(Cursor& c) {
  Rec r;
  r.start = c.pos;
  std::string h = c.bytes(c.u32at());
  r.fields = parseFields(h, *c.where);
  r.data = c.bytes(c.u32at());
  return r;
}

uint8_t op(const Rec& r, const std::string& where) {
  auto it = r.fields.find("op");
  if (it == r.fields.end() || it->second.size() != 1) throw Error(where + ": record without op");
  return static_cast<uint8_t>(it->second[0]);
}
uint32_t fu32(const Fields& f, const char* k, const std::string& where) {
  auto it = f.find(k);
  if (it == f.end() || it->second.size() != 4) throw Error(where + ": missing or bad field '" + k + "'");
  uint32_t v;
  std::memcpy(&v, it->second.data(), 4);
  return v;
}
uint64_t fu64(const Fields& f, const char* k, const std::string& where) {
  auto it = f.find(k);
  if (it == f.end() || it->second.size() != 8) throw Error(where + ": missing or bad field '" + k + "'");
  uint64_t v;
  std::memcpy(&v, it->second.data(), 8);
  return v;
}
int64_t ftime(const Fields& f, const char* k, const std::string& where) {
  auto it = f.find(k);
  if (it == f.end() || it->second.size() != 8) throw Error(where + ": missing or bad time '" + k + "'");
  uint32_t s, ns;
  std::memcpy(&s, it->second.data(), 4);
  std::memcpy(&ns, it->second.data() + 4, 4);
  return int64_t{s} * 1000000000 + ns;
}

Connection parseConnection(const Rec& r, const std::string& where) {
  Connection c;
  c.id = fu32(r.fields, "conn", where);
  auto t = r.fields.find("topic");
  if (t == r.fields.end()) throw Error(where + ": connection without topic");
  c.topic = t->second;
  Fields inner = parseFields(r.data, where);
  for (const char* k : {"type", "md5sum", "message_definition"})
    if (!inner.count(k)) throw Error(where + ": connection " + c.topic + " lacks " + k);
  c.type = inner["type"];
  c.md5 = inner["md5sum"];
  c.definition = inner["message_definition"];
  if (inner.count("callerid")) c.callerid = inner["callerid"];
  c.latching = inner.count("latching") && inner["latching"] == "1";
  return c;
}

std::string readAll(const std::string& path) {
  requireRegularFile(path, "bag");
  // one read into a string of the file's size (a stream's copy through a stringstream took
  // a fifth of the paper run's command for its 70 MB bag)
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) throw Error(path + ": cannot open (" + std::strerror(errno) + ")");
  std::string out;
  std::error_code ec;
  auto size = std::filesystem::file_size(path, ec);
  if (!ec) out.resize(static_cast<size_t>(size));
  size_t got = out.empty() ? 0 : std::fread(out.data(), 1, out.size(), f);
  out.resize(got);
  // whatever the size said, the rest of the file too (it may grow while read)
  char buf[65536];
  for (size_t n; (n = std::fread(buf, 1, sizeof buf, f)) > 0;) out.append(buf, n);
  bool failed = std::ferror(f) != 0;
  std::fclose(f);
  if (failed) throw Error(path + ": cannot read (" + std::strerror(errno) + ")");
  return out;
}

}  // namespace

Compression parseCompression(const std::string& s) {
  if (s == "none") return Compression::kNone;
  if (s == "bz2") return Compression::kBz2;
  if (s == "lz4") return Compression::kLz4;
  throw Error("unknown compression '" + s + "' (none, bz2, lz4)");
}

const char* compressionName(Compression c) {
  return c == Compression::kBz2 ? "bz2" : c == Compression::kLz4 ? "lz4" : "none";
}

// --- Sinks -------------------------------------------------------------------

namespace {
/// a bag may be written where nothing is, or over a regular file, in a folder we can write:
/// never over a device, a directory, a link or a pipe (as root, /dev/full would be replaced)
void checkTarget(const std::string& path) {
  checkOutputPath(path, OutputKind::kFile, "bag");
  // a folder that does not exist yet is made (runs/paper/run.bag)
  std::string dir = std::filesystem::path(path).parent_path().string();
  std::error_code ec;
  if (!dir.empty() && !std::filesystem::exists(dir, ec)) std::filesystem::create_directories(dir, ec);
}
}  // namespace

FileSink::FileSink(const std::string& path, bool sync) : path_(path), active_(path + ".active"), sync_(sync) {
  checkTarget(path_);
  checkTarget(active_);
  int fd = createFile(active_);  // mode 0644 at most, whatever the umask
  f_ = ::fdopen(fd, "wb");
  if (!f_) {
    ::close(fd);
    throw Error(active_ + ": cannot create (" + std::strerror(errno) + ")");
  }
}

FileSink::~FileSink() {
  if (f_) std::fclose(f_);  // not closed: the .active file stays for reindex
}

void FileSink::write(const void* p, size_t n) {
  if (n >= 64 * 1024) {
    // a chunk: straight to the kernel (stdio would split it around its small buffer)
    if (std::fflush(f_) != 0) throw Error(active_ + ": write failed (" + std::strerror(errno) + ")");
    const char* c = static_cast<const char*>(p);
    for (size_t done = 0; done < n;) {
      ssize_t k = ::write(::fileno(f_), c + done, n - done);
      if (k <= 0) {
        if (k < 0 && errno == EINTR) continue;
        throw Error(active_ + ": write failed (" + std::strerror(errno) + ")");
      }
      done += static_cast<size_t>(k);
    }
  } else if (std::fwrite(p, 1, n, f_) != n) {
    throw Error(active_ + ": write failed (" + std::strerror(errno) + ")");
  }
}

void FileSink::writeAt(uint64_t pos, const void* p, size_t n) {
  if (std::fflush(f_) != 0 || ::pwrite(::fileno(f_), p, n, static_cast<off_t>(pos)) != static_cast<ssize_t>(n))
    throw Error(active_ + ": write failed (" + std::strerror(errno) + ")");
}

void FileSink::flush() {
  if (std::fflush(f_) != 0) throw Error(active_ + ": write failed (" + std::strerror(errno) + ")");
}

void FileSink::abandon() {
  if (!f_) return;
  std::fclose(f_);
  f_ = nullptr;
  std::error_code ec;
  std::filesystem::remove(active_, ec);
}

void FileSink::close() {
  if (!f_) return;
  bool ok = std::fflush(f_) == 0;
  if (sync_) ok &= ::fsync(::fileno(f_)) == 0;
  ok &= std::fclose(f_) == 0;
  f_ = nullptr;
  if (!ok) throw Error(active_ + ": could not be written completely (" + std::strerror(errno) + ")");
  checkTarget(path_);
  std::error_code ec;
  std::filesystem::rename(active_, path_, ec);
  if (ec) throw Error(path_ + ": cannot rename from " + active_ + ": " + ec.message());
}

void MemorySink::writeAt(uint64_t pos, const void* p, size_t n) {
  if (pos + n > bytes_.size()) throw Error("memory: write past the end of the bag");
  std::memcpy(bytes_.data() + pos, p, n);
}

// --- Writer ------------------------------------------------------------------

Writer::Writer(const std::string& path, WriterOptions options)
    : Writer(std::make_unique<FileSink>(path, options.sync), options) {}

Writer::Writer(std::unique_ptr<Sink> sink, WriterOptions options) : sink_(std::move(sink)), opt_(options) {
  chunk_.reserve(opt_.chunk_threshold + 64 * 1024);
  put(kMagic, kMagicLen);
  // a header with index_pos 0 (unindexed) until close() rewrites it
  std::string h =
      header({{"op", u8(kOpFileHeader)}, {"index_pos", u64(0)}, {"conn_count", u32(0)}, {"chunk_count", u32(0)}});
  std::string rec = h + u32(static_cast<uint32_t>(kFileHeaderLength - (h.size() - 4))) +
                    std::string(kFileHeaderLength - (h.size() - 4), ' ');
  put(rec.data(), rec.size());
}

Writer::~Writer() {
  try {
    close();
  } catch (...) {
  }
}

void Writer::put(const void* p, size_t n) {
  sink_->write(p, n);
  pos_ += n;
}

uint32_t Writer::addConnection(const std::string& topic, const std::string& type, const std::string& md5,
                               const std::string& definition, const std::string& callerid, bool latching) {
  Connection c{static_cast<uint32_t>(conns_.size()), topic, type, md5, definition, callerid, latching};
  conns_.push_back(c);
  conn_in_bag_.push_back(false);
  chunk_index_.emplace_back();
  return c.id;
}

void Writer::write(uint32_t conn, int64_t time_ns, const void* data, size_t size) {
  if (closed_) throw Error(name() + ": write after close");
  if (conn >= conns_.size()) throw Error(name() + ": unknown connection " + std::to_string(conn));
  if (chunk_.empty()) {
    cur_ = ChunkInfo{pos_, time_ns, time_ns, {}};
  }
  if (!conn_in_bag_[conn]) {
    // rosbag writes a connection into the chunk where it first appears
    chunk_ += connectionRecord(conns_[conn]);
    conn_in_bag_[conn] = true;
  }
  chunk_index_[conn].push_back({time_ns, static_cast<uint32_t>(chunk_.size())});  // (few connections: small maps)
  // the message record, appended in place: header (op, conn, time), then the data
  if (time_ns < 0) time_ns = 0;
  const uint32_t sec = static_cast<uint32_t>(time_ns / 1000000000), nsec = static_cast<uint32_t>(time_ns % 1000000000);
  char h[4 + 8 + 13 + 17 + 4];
  char* w = h;
  auto put32 = [&](uint32_t v) {
    std::memcpy(w, &v, 4);
    w += 4;
  };
  auto putRaw = [&](const char* s, size_t n) {
    std::memcpy(w, s, n);
    w += n;
  };
  put32(38);
  put32(4), putRaw("op=", 3), *w++ = static_cast<char>(kOpMsgData);
  put32(9), putRaw("conn=", 5), put32(conn);
  put32(13), putRaw("time=", 5), put32(sec), put32(nsec);
  put32(static_cast<uint32_t>(size));
  chunk_.append(h, static_cast<size_t>(w - h));
  chunk_.append(static_cast<const char*>(data), size);
  cur_.start_ns = std::min(cur_.start_ns, time_ns);
  cur_.end_ns = std::max(cur_.end_ns, time_ns);
  ++messages_;
  if (chunk_.size() >= opt_.chunk_threshold) finishChunk();
  finishChunkOlderThan(time_ns);
}

void Writer::finishChunkOlderThan(int64_t now_ns) {
  if (opt_.chunk_duration_ns > 0 && !chunk_.empty() && now_ns - cur_.start_ns >= opt_.chunk_duration_ns) finishChunk();
}

void Writer::finishChunk() {
  if (chunk_.empty()) return;
  // header, then the chunk itself: no copy of an uncompressed chunk
  std::string h = header({{"op", u8(kOpChunk)},
                          {"compression", compressionName(opt_.compression)},
                          {"size", u32(static_cast<uint32_t>(chunk_.size()))}});
  if (opt_.compression == Compression::kNone) {
    h += u32(static_cast<uint32_t>(chunk_.size()));
    put(h.data(), h.size());
    put(chunk_.data(), chunk_.size());
  } else {
    std::string body = compress(opt_.compression, chunk_);
    h += u32(static_cast<uint32_t>(body.size()));
    put(h.data(), h.size());
    put(body.data(), body.size());
  }
  for (uint32_t conn = 0; conn < chunk_index_.size(); ++conn) {
    auto& entries = chunk_index_[conn];
    if (entries.empty()) continue;
    cur_.counts[conn] = static_cast<uint32_t>(entries.size());
    // count x (u32 sec, u32 nsec, u32 offset), written in place
    std::string data(entries.size() * 12, '\0');
    char* w = data.data();
    for (auto& e : entries) {
      int64_t t = e.time_ns < 0 ? 0 : e.time_ns;
      uint32_t v[3] = {static_cast<uint32_t>(t / 1000000000), static_cast<uint32_t>(t % 1000000000), e.offset};
      std::memcpy(w, v, 12);
      w += 12;
    }
    std::string ix = record({{"op", u8(kOpIndexData)},
                             {"ver", u32(1)},
                             {"conn", u32(conn)},
                             {"count", u32(static_cast<uint32_t>(entries.size()))}},
                            data);
    put(ix.data(), ix.size());
  }
  // a finished chunk reaches the disk: a killed writer loses at most the open one
  sink_->flush();
  chunks_.push_back(cur_);
  chunk_.clear();  // keeps its capacity: no reallocation per chunk
  for (auto& e : chunk_index_) e.clear();
}

void Writer::abandon() {
  if (closed_) return;
  closed_ = true;
  sink_->abandon();
}

void Writer::close() {
  if (closed_) return;
  closed_ = true;
  finishChunk();
  uint64_t index_pos = pos_;
  for (auto& c : conns_) {
    std::string r = connectionRecord(c);
    put(r.data(), r.size());
  }
  for (auto& ci : chunks_) {
    std::string data;
    for (auto& [conn, count] : ci.counts) data += u32(conn) + u32(count);
    std::string r = record({{"op", u8(kOpChunkInfo)},
                            {"ver", u32(1)},
                            {"chunk_pos", u64(ci.pos)},
                            {"start_time", rtime(ci.start_ns)},
                            {"end_time", rtime(ci.end_ns)},
                            {"count", u32(static_cast<uint32_t>(ci.counts.size()))}},
                           data);
    put(r.data(), r.size());
  }
  // the header now points at the index
  std::string h = header({{"op", u8(kOpFileHeader)},
                          {"index_pos", u64(index_pos)},
                          {"conn_count", u32(static_cast<uint32_t>(conns_.size()))},
                          {"chunk_count", u32(static_cast<uint32_t>(chunks_.size()))}});
  sink_->writeAt(kMagicLen, h.data(), h.size());
  sink_->close();
}

// --- Reader ------------------------------------------------------------------

Reader::Reader(const std::string& path) : path_(path) {
  bytes_ = readAll(path);
  parse();
}

Reader Reader::fromBytes(std::string bytes, const std::string& name) {
  Reader r;
  r.path_ = name;
  r.bytes_ = std::move(bytes);
  r.parse();
  return r;
}

void Reader::parse() {
  const std::string& path = path_;
  info_.path = path;
  info_.size = bytes_.size();
  if (bytes_.size() < kMagicLen || bytes_.compare(0, kMagicLen, kMagic) != 0)
    throw Error(path + ": not a ROS bag (no '#ROSBAG V2.0' at the start)");
  Cursor c{bytes_.data(), bytes_.size(), kMagicLen, &path_};
  Rec h = readRecord(c);
  if (op(h, path) != kOpFileHeader) c.fail("the first record is not the bag header");
  uint64_t index_pos = fu64(h.fields, "index_pos", path);
  uint32_t conn_count = fu32(h.fields, "conn_count", path);
  uint32_t chunk_count = fu32(h.fields, "chunk_count", path);
  if (index_pos == 0) throw Error(path + ": the bag is unindexed (its writer did not finish): catsim-bag reindex it");
  if (index_pos >= bytes_.size())
    throw Error(path + ": index position " + std::to_string(index_pos) + " is past the end of the file (truncated?)");
  c.pos = index_pos;
  for (uint32_t i = 0; i < conn_count; ++i) {
    Rec r = readRecord(c);
    if (op(r, path) != kOpConnection) c.fail("expected a connection record in the index");
    Connection conn = parseConnection(r, path);
    if (auto seen = conns_.find(conn.id); seen != conns_.end())
      c.fail("two connections have id " + std::to_string(conn.id) + " (" + printable(seen->second.topic) + " and " +
             printable(conn.topic) + "): the bag is damaged");
    conns_[conn.id] = conn;
    info_.connections.push_back(conn);
  }
  for (uint32_t i = 0; i < chunk_count; ++i) {
    Rec r = readRecord(c);
    if (op(r, path) != kOpChunkInfo) c.fail("expected a chunk info record in the index");
    Chunk ch{fu64(r.fields, "chunk_pos", path), ftime(r.fields, "start_time", path), ftime(r.fields, "end_time", path)};
    if (ch.pos >= index_pos) c.fail("chunk position past the index");
    uint32_t n = fu32(r.fields, "count", path);
    if (r.data.size() != size_t{n} * 8) c.fail("chunk info counts do not match");
    for (uint32_t k = 0; k < n; ++k) {
      uint32_t id, cnt;
      std::memcpy(&id, r.data.data() + k * 8, 4);
      std::memcpy(&cnt, r.data.data() + k * 8 + 4, 4);
      if (!conns_.count(id)) c.fail("chunk info names unknown connection " + std::to_string(id));
      info_.counts[id] += cnt;
      info_.messages += cnt;
    }
    if (i == 0 || ch.start_ns < info_.start_ns) info_.start_ns = ch.start_ns;
    if (i == 0 || ch.end_ns > info_.end_ns) info_.end_ns = ch.end_ns;
    chunk_list_.push_back(ch);
    // the chunk header: compression and sizes
    Cursor cc{bytes_.data(), bytes_.size(), ch.pos, &path_};
    std::string hh = cc.bytes(cc.u32at());
    Fields cf = parseFields(hh, path);
    if (!cf.count("compression")) cc.fail("chunk without compression field");
    info_.compression_chunks[cf["compression"]]++;
    info_.uncompressed_bytes += fu32(cf, "size", path);
    info_.compressed_bytes += cc.u32at();
  }
  info_.chunks = chunk_count;
}

void Reader::forEach(const std::function<void(const Message&)>& fn, const std::vector<std::string>& topics) {
  skipped_ = 0;
  std::vector<Message> all;
  for (auto& ch : chunk_list_) {
    Cursor c{bytes_.data(), bytes_.size(), ch.pos, &path_};
    Rec r = readRecord(c);
    if (op(r, path_) != kOpChunk) c.fail("expected a chunk");
    std::string where = path_ + ": chunk at " + std::to_string(ch.pos);
    std::string data =
        decompress(r.fields["compression"], r.data.data(), r.data.size(), fu32(r.fields, "size", path_), where);
    Cursor in{data.data(), data.size(), 0, &where};
    while (in.pos < in.n) {
      Rec m = readRecord(in);
      uint8_t o = op(m, where);
      if (o == kOpConnection) continue;
      if (o != kOpMsgData) in.fail("unexpected record in a chunk");
      uint32_t id = fu32(m.fields, "conn", where);
      auto it = conns_.find(id);
      if (it == conns_.end()) in.fail("message of unknown connection " + std::to_string(id));
      if (!topics.empty() && std::find(topics.begin(), topics.end(), it->second.topic) == topics.end()) continue;
      int64_t t = ftime(m.fields, "time", where);
      if (t < ch.start_ns || t > ch.end_ns) {
        ++skipped_;  // a damaged time: replaying it would wait for ever
        continue;
      }
      all.push_back({&it->second, t, std::move(m.data)});
    }
  }
  std::stable_sort(all.begin(), all.end(), [](const Message& a, const Message& b) { return a.time_ns < b.time_ns; });
  for (auto& m : all) fn(m);
}

const void* decode(const msg::TypeInfo& t, const Message& m, std::vector<uint64_t>& buf, const std::string& bag) {
  std::string err;
  auto need = msg::decodedSize(t, m.data.data(), m.data.size(), &err);
  if (!need) throw Error(bag + ": a " + t.name + " message on " + m.conn->topic + " is malformed: " + err);
  buf.assign(*need / 8 + 2, 0);
  msg::deserialize(t, m.data.data(), m.data.size(), buf.data(), buf.size() * 8, &err);
  return buf.data();
}

uint64_t reindex(const std::string& in, const std::string& out) {
  std::string bytes = readAll(in);
  if (bytes.size() < kMagicLen || bytes.compare(0, kMagicLen, kMagic) != 0)
    throw Error(in + ": not a ROS bag (no '#ROSBAG V2.0' at the start)");
  Cursor c{bytes.data(), bytes.size(), kMagicLen, &in};
  Rec h = readRecord(c);
  if (op(h, in) != kOpFileHeader) c.fail("the first record is not the bag header");
  // walk the chunks, each parsed whole before it counts; stop at the first one that is
  // incomplete or damaged (a crash, a full disk)
  struct Staged {
    std::vector<Connection> conns;
    std::vector<std::pair<uint32_t, Rec>> messages;  // old connection id, record
  };
  std::vector<Staged> chunks;
  std::map<uint32_t, bool> known;
  uint64_t kept = 0;
  while (c.pos < c.n) {
    try {
      Rec r = readRecord(c);
      uint8_t o = op(r, in);
      if (o == kOpIndexData || o == kOpChunkInfo || o == kOpConnection) continue;  // index records
      if (o != kOpChunk) break;
      std::string where = in + ": chunk at " + std::to_string(r.start);
      std::string data =
          decompress(r.fields["compression"], r.data.data(), r.data.size(), fu32(r.fields, "size", in), where);
      Staged st;
      Cursor ic{data.data(), data.size(), 0, &where};
      std::map<uint32_t, bool> seen = known;
      while (ic.pos < ic.n) {
        Rec m = readRecord(ic);
        uint8_t mo = op(m, where);
        if (mo == kOpConnection) {
          Connection conn = parseConnection(m, where);
          if (!seen[conn.id]) st.conns.push_back(conn);
          seen[conn.id] = true;
        } else if (mo == kOpMsgData) {
          uint32_t id = fu32(m.fields, "conn", where);
          ftime(m.fields, "time", where);
          if (seen.count(id)) st.messages.emplace_back(id, std::move(m));
        }
      }
      known = std::move(seen);
      kept += st.messages.size();
      chunks.push_back(std::move(st));
    } catch (const Error&) {
      break;  // a record cut off, a chunk that does not decompress or parse
    }
  }
  if (kept == 0)
    throw Error(in + ": recovered nothing: no complete chunk with messages in its " + std::to_string(bytes.size()) +
                " bytes");
  bool written = false;
  try {
    Writer w(out, WriterOptions{});
    std::map<uint32_t, uint32_t> remap;  // old conn id -> new
    for (auto& st : chunks) {
      for (auto& conn : st.conns)
        remap[conn.id] =
            w.addConnection(conn.topic, conn.type, conn.md5, conn.definition, conn.callerid, conn.latching);
      for (auto& [id, m] : st.messages)
        w.write(remap.at(id), ftime(m.fields, "time", in), m.data.data(), m.data.size());
    }
    w.close();
    written = true;
    // what was written must read back whole
    if (Reader(out).info().messages != kept) throw Error(out + ": the recovered bag does not read back whole");
  } catch (...) {
    std::error_code ec;
    std::filesystem::remove(out + ".active", ec);
    if (written) std::filesystem::remove(out, ec);  // ours, but unreadable
    throw;
  }
  return kept;
}

}  // namespace catsim::bag
