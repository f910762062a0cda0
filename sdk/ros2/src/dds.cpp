// catsim::ros2::Participant on Cyclone DDS: a sertype of its own per catsim type whose samples
// are catsim chunks and whose serialised form is catsim::ros2's CDR (the way rmw_cyclonedds
// gives Cyclone ROS 2's types), so no type code is generated.
#include <catsim/ros2/dds.hpp>
#include <catsim/ros2/types.hpp>

#include <catsim/error.hpp>

#include <dds/dds.h>
#include <dds/ddsi/ddsi_serdata.h>
#include <dds/ddsi/ddsi_sertype.h>
#include <dds/ddsi/q_radmin.h>

#include <cstdio>
#include <cstring>
#include <functional>
#include <map>
#include <mutex>

namespace catsim::ros2 {

namespace {

struct Sertype {
  ddsi_sertype base;          // first: Cyclone's pointer is this struct's
  const msg::TypeInfo* info;  // null: a type whose samples are CDR already (ros_discovery_info's)
  std::string name;
};

struct Serdata {
  ddsi_serdata base;  // first
  std::string bytes;  // ROS 2 CDR: the encapsulation header, then the payload
};

/// what dds_write takes: a chunk
struct WriteSample {
  const void* chunk;
};

const msg::TypeInfo& infoOf(const ddsi_sertype* t) {
  return *reinterpret_cast<const Sertype*>(t)->info;
}

// --- the sertype ----------------------------------------------------------------------------

void stFree(ddsi_sertype* t) {
  ddsi_sertype_fini(t);
  delete reinterpret_cast<Sertype*>(t);
}
void stZeroSamples(const ddsi_sertype*, void*, size_t) {}
void stReallocSamples(void** ptrs, const ddsi_sertype*, void*, size_t, size_t count) {
  for (size_t i = 0; i < count; ++i) ptrs[i] = nullptr;  // samples are the caller's (dds_takecdr only)
}
void stFreeSamples(const ddsi_sertype*, void**, size_t, dds_free_op_t) {}
bool stEqual(const ddsi_sertype* a, const ddsi_sertype* b) {
  auto* x = reinterpret_cast<const Sertype*>(a);
  auto* y = reinterpret_cast<const Sertype*>(b);
  return x->info == y->info && x->name == y->name;
}
uint32_t stHash(const ddsi_sertype* t) {
  return static_cast<uint32_t>(std::hash<std::string>{}(reinterpret_cast<const Sertype*>(t)->name));
}

const ddsi_sertype_ops kSertypeOps = {
    ddsi_sertype_v0, nullptr, stFree, stZeroSamples, stReallocSamples, stFreeSamples, stEqual, stHash,
    nullptr,  // type_id
    nullptr,  // type_map
    nullptr,  // type_info
    nullptr,  // derive_sertype
    nullptr,  // get_serialized_size
    nullptr,  // serialize_into
};

// --- the serdata ----------------------------------------------------------------------------

Serdata* makeSerdata(const ddsi_sertype* type, ddsi_serdata_kind kind) {
  auto* d = new Serdata();
  ddsi_serdata_init(&d->base, type, kind);
  return d;
}

bool sdEqkey(const ddsi_serdata*, const ddsi_serdata*) {
  return true;
}  // keyless
uint32_t sdSize(const ddsi_serdata* d) {
  return static_cast<uint32_t>(reinterpret_cast<const Serdata*>(d)->bytes.size());
}

ddsi_serdata* sdFromSer(const ddsi_sertype* type, ddsi_serdata_kind kind, const nn_rdata* frag, size_t size) {
  Serdata* d = makeSerdata(type, kind);
  d->bytes.resize(size);
  uint32_t off = 0;
  for (; frag; frag = frag->nextfrag) {
    if (frag->maxp1 <= off) continue;  // a fragment that adds nothing
    const unsigned char* payload = NN_RMSG_PAYLOADOFF(frag->rmsg, NN_RDATA_PAYLOAD_OFF(frag));
    uint32_t n = frag->maxp1 - off;
    if (off + n > size) n = static_cast<uint32_t>(size - off);
    std::memcpy(d->bytes.data() + off, payload + off - frag->min, n);
    off += n;
  }
  return &d->base;
}

ddsi_serdata* sdFromSerIov(const ddsi_sertype* type, ddsi_serdata_kind kind, ddsrt_msg_iovlen_t niov,
                           const ddsrt_iovec_t* iov, size_t size) {
  Serdata* d = makeSerdata(type, kind);
  d->bytes.reserve(size);
  for (ddsrt_msg_iovlen_t i = 0; i < niov; ++i)
    d->bytes.append(static_cast<const char*>(iov[i].iov_base), iov[i].iov_len);
  return &d->base;
}

ddsi_serdata* sdFromKeyhash(const ddsi_sertype* type, const ddsi_keyhash*) {
  Serdata* d = makeSerdata(type, SDK_KEY);
  d->bytes.assign("\x00\x01\x00\x00", 4);
  return &d->base;
}

ddsi_serdata* sdFromSample(const ddsi_sertype* type, ddsi_serdata_kind kind, const void* sample) {
  Serdata* d = makeSerdata(type, kind);
  const void* chunk = static_cast<const WriteSample*>(sample)->chunk;
  if (kind == SDK_DATA && !reinterpret_cast<const Sertype*>(type)->info)
    d->bytes = *static_cast<const std::string*>(chunk);  // CDR already
  else if (kind == SDK_DATA)
    d->bytes = toCdr(infoOf(type), chunk);
  else
    d->bytes.assign("\x00\x01\x00\x00", 4);
  return &d->base;
}

void sdToSer(const ddsi_serdata* d, size_t off, size_t sz, void* buf) {
  std::memcpy(buf, reinterpret_cast<const Serdata*>(d)->bytes.data() + off, sz);
}

ddsi_serdata* sdToSerRef(const ddsi_serdata* d, size_t off, size_t sz, ddsrt_iovec_t* ref) {
  ref->iov_base = const_cast<char*>(reinterpret_cast<const Serdata*>(d)->bytes.data()) + off;
  ref->iov_len = static_cast<ddsrt_iov_len_t>(sz);
  return ddsi_serdata_ref(d);
}

void sdToSerUnref(ddsi_serdata* d, const ddsrt_iovec_t*) {
  ddsi_serdata_unref(d);
}

bool sdToSample(const ddsi_serdata* d, void* sample, void**, void*) {
  *static_cast<std::string*>(sample) = reinterpret_cast<const Serdata*>(d)->bytes;
  return true;
}

ddsi_serdata* sdToUntyped(const ddsi_serdata* d) {
  Serdata* u = makeSerdata(d->type, SDK_KEY);
  u->bytes.assign("\x00\x01\x00\x00", 4);
  u->base.type = nullptr;
  return &u->base;
}

bool sdUntypedToSample(const ddsi_sertype*, const ddsi_serdata*, void*, void**, void*) {
  return true;
}

void sdFree(ddsi_serdata* d) {
  delete reinterpret_cast<Serdata*>(d);
}

size_t sdPrint(const ddsi_sertype* type, const ddsi_serdata* d, char* buf, size_t size) {
  return static_cast<size_t>(std::snprintf(buf, size, "%s, %zu bytes",
                                           reinterpret_cast<const Sertype*>(type)->name.c_str(),
                                           reinterpret_cast<const Serdata*>(d)->bytes.size()));
}

void sdKeyhash(const ddsi_serdata*, ddsi_keyhash* buf, bool) {
  std::memset(buf, 0, sizeof *buf);
}

const ddsi_serdata_ops kSerdataOps = {
    sdEqkey,      sdSize,     sdFromSer,   sdFromSerIov,      sdFromKeyhash, sdFromSample, sdToSer,   sdToSerRef,
    sdToSerUnref, sdToSample, sdToUntyped, sdUntypedToSample, sdFree,        sdPrint,      sdKeyhash,
#ifdef DDS_HAS_SHM
    nullptr,  // get_sample_size
    nullptr,  // from_iox_buffer
#endif
};

/// a dotted IPv4 address (what goes into Cyclone's configuration is checked first)
bool ipv4(const std::string& a) {
  int parts = 0;
  size_t i = 0;
  while (i <= a.size()) {
    size_t j = a.find('.', i);
    if (j == std::string::npos) j = a.size();
    if (j == i || j - i > 3) return false;
    int v = 0;
    for (size_t k = i; k < j; ++k) {
      if (a[k] < '0' || a[k] > '9') return false;
      v = v * 10 + (a[k] - '0');
    }
    if (v > 255) return false;
    ++parts;
    i = j + 1;
  }
  return parts == 4;
}

std::string configXml(const ParticipantOptions& o) {
  std::string x = "<CycloneDDS><Domain Id=\"any\"><General>";
  if (!o.interface.empty()) x += "<Interfaces><NetworkInterface address=\"" + o.interface + "\"/></Interfaces>";
  if (!o.peers.empty()) x += "<AllowMulticast>false</AllowMulticast>";
  x += "</General><Discovery><ParticipantIndex>auto</ParticipantIndex><MaxAutoParticipantIndex>64</"
       "MaxAutoParticipantIndex>";
  if (!o.peers.empty()) {
    x += "<Peers>";
    for (auto& p : o.peers) x += "<Peer Address=\"" + p + "\"/>";
    x += "</Peers>";
  }
  // a reliable writer's heartbeats soon after a write (Cyclone: 5 ms at the soonest, then 100 ms):
  // lock step waits for the acknowledgements they ask for
  x +=
      "</Discovery><Internal><HeartbeatInterval min=\"100 us\" minsched=\"100 us\">1 ms</HeartbeatInterval></Internal>";
  return x + "</Domain></CycloneDDS>";
}

[[noreturn]] void fail(const std::string& what, dds_return_t rc) {
  throw Error("ros2: " + what + ": " + dds_strretcode(rc));
}

dds_qos_t* qosOf(const Qos& q, const std::string& hash) {
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, q.reliable ? DDS_RELIABILITY_RELIABLE : DDS_RELIABILITY_BEST_EFFORT, DDS_MSECS(100));
  dds_qset_durability(qos, q.transient_local ? DDS_DURABILITY_TRANSIENT_LOCAL : DDS_DURABILITY_VOLATILE);
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, static_cast<int32_t>(q.depth));
  dds_data_representation_id_t xcdr1 = DDS_DATA_REPRESENTATION_XCDR1;
  dds_qset_data_representation(qos, 1, &xcdr1);
  std::string user = "typehash=" + hash + ";";  // as rmw puts it (REP-2011)
  dds_qset_userdata(qos, user.data(), user.size());
  return qos;
}

Guid guidOf(dds_entity_t e) {
  dds_guid_t g{};
  dds_get_guid(e, &g);
  Guid out;
  std::memcpy(out.data(), g.v, out.size());
  return out;
}

// CDR's little-endian pieces, aligned from the end of the encapsulation header
void put32(std::string& b, uint32_t v) {
  while ((b.size() - 4) % 4) b += '\0';
  char c[4];
  std::memcpy(c, &v, 4);
  b.append(c, 4);
}
void putGid(std::string& b, const Guid& g, bool legacy) {
  b.append(reinterpret_cast<const char*>(g.data()), g.size());
  if (legacy) b.append(8, '\0');
}
void putString(std::string& b, const std::string& s) {
  put32(b, static_cast<uint32_t>(s.size() + 1));
  b += s;
  b += '\0';
}

}  // namespace

struct Participant::Impl {
  ParticipantOptions options;
  dds_entity_t participant{0};
  dds_entity_t discovery_writer{0};                                 // ros_discovery_info
  dds_entity_t publications{0}, subscriptions{0}, participants{0};  // discovery's built-in topics
  std::vector<dds_entity_t> writers, readers;
  std::map<std::pair<std::string, const msg::TypeInfo*>, dds_entity_t> topics;

  dds_entity_t topic(const std::string& name, const msg::TypeInfo& type) {
    auto key = std::make_pair(name, &type);
    if (auto it = topics.find(key); it != topics.end()) return it->second;
    const Description& d = describe(type);
    return topics[key] = makeTopic("rt" + name, d.dds_name, &type);
  }

  /// a writer or reader (`create`: dds_create_writer or dds_create_reader) of `topic`, kept in
  /// `kept` for ros_discovery_info
  dds_entity_t endpoint(dds_entity_t (*create)(dds_entity_t, dds_entity_t, const dds_qos_t*, const dds_listener_t*),
                        const char* what, const std::string& name, const msg::TypeInfo& type, const Qos& qos,
                        std::vector<dds_entity_t>& kept) {
    dds_qos_t* q = qosOf(qos, describe(type).hash);
    dds_entity_t e = create(participant, topic(name, type), q, nullptr);
    dds_delete_qos(q);
    if (e < 0) fail(what + name, e);
    kept.push_back(e);
    return e;
  }

  dds_entity_t makeTopic(const std::string& wire, const std::string& dds_name, const msg::TypeInfo* type) {
    auto* st = new Sertype();
    st->info = type;
    st->name = dds_name;
    ddsi_sertype_init(&st->base, dds_name.c_str(), &kSertypeOps, &kSerdataOps, true);
    ddsi_sertype* base = &st->base;
    dds_entity_t t = dds_create_topic_sertype(participant, wire.c_str(), &base, nullptr, nullptr, nullptr);
    if (t < 0) {
      ddsi_sertype_unref(base);
      fail("topic " + wire, t);
    }
    return t;
  }

  /// the alive samples of a built-in discovery topic
  template <class T, class F>
  void readBuiltin(dds_entity_t& reader, dds_entity_t topic, F&& each) {
    if (!reader) {
      reader = dds_create_reader(participant, topic, nullptr, nullptr);
      if (reader < 0) fail("discovery's built-in reader", reader);
    }
    constexpr size_t kMax = 64;
    for (;;) {
      void* samples[kMax] = {};
      dds_sample_info_t infos[kMax];
      // take what ended, read what lives (a read sample stays for the next call)
      dds_return_t gone =
          dds_take_mask(reader, samples, infos, kMax, kMax,
                        DDS_NOT_ALIVE_DISPOSED_INSTANCE_STATE | DDS_NOT_ALIVE_NO_WRITERS_INSTANCE_STATE);
      if (gone > 0) dds_return_loan(reader, samples, gone);
      if (gone == static_cast<dds_return_t>(kMax)) continue;
      break;
    }
    void* samples[256] = {};
    dds_sample_info_t infos[256];
    dds_return_t n = dds_read_mask(reader, samples, infos, 256, 256, DDS_ALIVE_INSTANCE_STATE);
    for (dds_return_t i = 0; i < n; ++i)
      if (infos[i].valid_data) each(*static_cast<const T*>(samples[i]));
    if (n > 0) dds_return_loan(reader, samples, n);
  }
};

Participant::Participant(const ParticipantOptions& o) : impl_(std::make_unique<Impl>()) {
  if (o.domain > 232) throw Error("ros2: domain " + std::to_string(o.domain) + " is out of range (0 to 232)");
  for (auto& a : o.peers)
    if (!ipv4(a)) throw Error("ros2: peer '" + a + "' is not an IPv4 address (four numbers 0 to 255: 127.0.0.1)");
  if (!o.interface.empty() && !ipv4(o.interface))
    throw Error("ros2: interface '" + o.interface + "' is not an IPv4 address");
  static std::mutex m;
  static std::map<uint32_t, dds_entity_t> domains;  // one configuration a domain per process
  {
    std::lock_guard lock(m);
    if (!domains.count(o.domain)) {
      dds_entity_t dom = dds_create_domain(o.domain, configXml(o).c_str());
      if (dom < 0 && dom != DDS_RETCODE_PRECONDITION_NOT_MET) fail("domain " + std::to_string(o.domain), dom);
      domains[o.domain] = dom;
    }
  }
  impl_->options = o;
  // as rmw puts it in a participant's USER_DATA (the security enclave of its nodes)
  dds_qos_t* pq = dds_create_qos();
  const char enclave[] = "enclave=/;";
  dds_qset_userdata(pq, enclave, sizeof enclave - 1);
  impl_->participant = dds_create_participant(o.domain, pq, nullptr);
  dds_delete_qos(pq);
  if (impl_->participant < 0) fail("participant", impl_->participant);
}

Guid Participant::guid() const {
  return guidOf(impl_->participant);
}

void Participant::announce() {
  const Description& d = participantEntitiesInfo(impl_->options.legacy_gid);
  if (!impl_->discovery_writer) {
    // rmw_dds_common's QoS for it: reliable, transient-local, keep last 1
    dds_qos_t* q = qosOf(Qos{true, true, 1}, d.hash);
    dds_entity_t t = impl_->makeTopic("ros_discovery_info", d.dds_name, nullptr);
    impl_->discovery_writer = dds_create_writer(impl_->participant, t, q, nullptr);
    dds_delete_qos(q);
    if (impl_->discovery_writer < 0) fail("writer of ros_discovery_info", impl_->discovery_writer);
  }
  bool legacy = impl_->options.legacy_gid;
  std::string b("\x00\x01\x00\x00", 4);
  putGid(b, guid(), legacy);
  put32(b, 1);  // one node
  putString(b, impl_->options.node_namespace);
  putString(b, impl_->options.node_name);
  put32(b, static_cast<uint32_t>(impl_->readers.size()));
  for (dds_entity_t r : impl_->readers) putGid(b, guidOf(r), legacy);
  put32(b, static_cast<uint32_t>(impl_->writers.size()));
  for (dds_entity_t w : impl_->writers) putGid(b, guidOf(w), legacy);
  WriteSample s{&b};
  dds_return_t rc = dds_write(impl_->discovery_writer, &s);
  if (rc < 0) fail("write of ros_discovery_info", rc);
}

std::vector<Endpoint> Participant::discovered() {
  std::vector<Endpoint> out;
  Guid self = guid();
  auto add = [&](const dds_builtintopic_endpoint_t& e, bool writer) {
    Endpoint ep;
    std::memcpy(ep.guid.data(), e.key.v, 16);
    std::memcpy(ep.participant.data(), e.participant_key.v, 16);
    if (ep.participant == self) return;
    ep.topic = e.topic_name ? e.topic_name : "";
    ep.type = e.type_name ? e.type_name : "";
    ep.writer = writer;
    out.push_back(std::move(ep));
  };
  impl_->readBuiltin<dds_builtintopic_endpoint_t>(impl_->publications, DDS_BUILTIN_TOPIC_DCPSPUBLICATION,
                                                  [&](const dds_builtintopic_endpoint_t& e) { add(e, true); });
  impl_->readBuiltin<dds_builtintopic_endpoint_t>(impl_->subscriptions, DDS_BUILTIN_TOPIC_DCPSSUBSCRIPTION,
                                                  [&](const dds_builtintopic_endpoint_t& e) { add(e, false); });
  return out;
}

size_t Participant::participants() {
  size_t n = 0;
  Guid self = guid();
  impl_->readBuiltin<dds_builtintopic_participant_t>(impl_->participants, DDS_BUILTIN_TOPIC_DCPSPARTICIPANT,
                                                     [&](const dds_builtintopic_participant_t& p) {
                                                       Guid g;
                                                       std::memcpy(g.data(), p.key.v, 16);
                                                       if (g != self) ++n;
                                                     });
  return n;
}

Participant::~Participant() {
  if (impl_->participant > 0) dds_delete(impl_->participant);
}

Participant::Writer Participant::writer(const std::string& topic, const msg::TypeInfo& type, const Qos& qos) {
  Writer w;
  w.entity_ = impl_->endpoint(dds_create_writer, "writer of ", topic, type, qos, impl_->writers);
  w.type_ = &type;
  return w;
}

Participant::Reader Participant::reader(const std::string& topic, const msg::TypeInfo& type, const Qos& qos) {
  Reader r;
  r.entity_ = impl_->endpoint(dds_create_reader, "reader of ", topic, type, qos, impl_->readers);
  r.type_ = &type;
  return r;
}

void Participant::Writer::write(const void* chunk) {
  WriteSample s{chunk};
  dds_return_t rc = dds_write(entity_, &s);
  if (rc < 0) fail(std::string("write of ") + type_->name, rc);
}

uint32_t Participant::Writer::matched() const {
  dds_publication_matched_status_t st{};
  dds_get_publication_matched_status(entity_, &st);
  return st.current_count;
}

std::vector<Guid> Participant::Writer::matchedReaders() const {
  dds_instance_handle_t handles[256];
  dds_return_t n = dds_get_matched_subscriptions(entity_, handles, 256);
  std::vector<Guid> out;
  for (dds_return_t i = 0; i < n && i < 256; ++i) {
    dds_builtintopic_endpoint_t* e = dds_get_matched_subscription_data(entity_, handles[i]);
    if (!e) continue;
    Guid g;
    std::memcpy(g.data(), e->key.v, 16);
    out.push_back(g);
    dds_builtintopic_free_endpoint(e);
  }
  return out;
}

bool Participant::Writer::waitForAcks(double seconds) {
  return dds_wait_for_acks(entity_, static_cast<dds_duration_t>(seconds * 1e9)) == DDS_RETCODE_OK;
}

Guid Participant::Writer::guid() const {
  return guidOf(entity_);
}

Guid Participant::Reader::guid() const {
  return guidOf(entity_);
}

uint32_t Participant::Reader::matched() const {
  dds_subscription_matched_status_t st{};
  dds_get_subscription_matched_status(entity_, &st);
  return st.current_count;
}

const void* Participant::Reader::take(std::vector<uint64_t>& buf, size_t* size) {
  for (;;) {
    ddsi_serdata* sd = nullptr;
    dds_sample_info_t info{};
    dds_return_t n = dds_takecdr(entity_, &sd, 1, &info, DDS_ANY_STATE);
    if (n <= 0) return nullptr;
    const std::string& bytes = reinterpret_cast<Serdata*>(sd)->bytes;
    bool ok = false;
    if (info.valid_data) {
      auto need = cdrDecodedSize(*type_, bytes.data(), bytes.size());
      if (need) {
        buf.assign(*need / 8 + 2, 0);
        ok = fromCdr(*type_, bytes.data(), bytes.size(), buf.data(), buf.size() * 8);
        if (size) *size = *need;
      }
      if (!ok) ++malformed_;
    }
    ddsi_serdata_unref(sd);
    if (ok) return buf.data();
  }
}

}  // namespace catsim::ros2
