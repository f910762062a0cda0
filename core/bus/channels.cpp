// Channels: a tool's are iceoryx ports; the host's are local (a mutex, bounded queues that drop
// the oldest as iceoryx's do, a history for late subscribers, chunks reused from a free list),
// offered to the broker or listened to there only when another process asks.
#include "../config/error.hpp"
#include "bus_impl.hpp"
#include "limits.hpp"

#include <iceoryx_posh/mepoo/chunk_header.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <new>

namespace catsim::core {

thread_local constinit GateThread t_gate{};

namespace {

[[gnu::noinline, gnu::cold]] LocalChunk* newChunk(uint32_t capacity) {
  void* mem = ::operator new (sizeof(LocalChunk) + capacity, std::align_val_t{alignof(LocalChunk)});
  auto* c = new (mem) LocalChunk{};
  c->capacity = capacity;
  return c;
}

void freeChunk(LocalChunk* c) {
  c->~LocalChunk();
  ::operator delete (static_cast<void*>(c), std::align_val_t{alignof(LocalChunk)});
}

// under ch.m: a chunk nobody holds, to loan again
void toFree(LocalChannel& ch, LocalChunk* c) {
  c->next_free = ch.free;
  ch.free = c;
}

// under ch.m
void unref(LocalChannel& ch, LocalChunk* c) {
  if (--c->refs == 0) toFree(ch, c);
}

// under ch.m: the newest free chunk that holds `size` bytes (the host loans every chunk of a
// channel at its max_size, so it is the first), else a new one
LocalChunk* loanLocked(LocalChannel& ch, uint32_t size) {
  for (LocalChunk** at = &ch.free; *at; at = &(*at)->next_free)
    if ((*at)->capacity >= size) {
      LocalChunk* c = *at;
      *at = c->next_free;
      return c;
    }
  return newChunk(size);
}

// a copy for the broker's subscribers (under ch.m); a dry pool costs them messages, never the run
void toBroker(LocalChannel& ch, const LocalChunk& c) {
  checkStillAttached();  // a host on another process's broker (iox-roudi)
  // nobody there (the tool left) and no history to keep current: no copy
  if (!ch.history && !ch.out->hasSubscribers()) return;
  if (ch.out_interval_ns > 0) {
    int64_t now =
        std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
            .count();
    if (now - ch.out_last_ns < ch.out_interval_ns) return;
    ch.out_last_ns = now;
  }
  uint32_t size = std::max(c.capacity, c.meta.used);
  auto r = ch.out->loan(size, 8, sizeof(ChunkMeta), alignof(ChunkMeta));
  if (r.has_error()) {
    if (!ch.out_short)
      std::fprintf(stderr,
                   "catsim-host: warning: %s: the broker's pool for other processes is exhausted; they miss "
                   "messages (the run goes on)\n",
                   ch.topic.c_str());
    ch.out_short = true;
    return;
  }
  void* p = r.value();
  std::memcpy(p, const_cast<LocalChunk&>(c).payload(), c.meta.used);
  *static_cast<ChunkMeta*>(iox::mepoo::ChunkHeader::fromUserPayload(p)->userHeader()) = c.meta;
  ch.out->publish(p);
}

// under ch.m: a queue came or went, or the channel went to the broker (Bus::readersChanged)
void countReaders(LocalChannel& ch) {
  ch.readers_changed->fetch_add(1, std::memory_order_acq_rel);
}

// copies n bytes in a few fixed moves up to 64 (a message of a car's channel: no call into the
// library, so a take or publish needs no registers saved around one), else by memcpy
[[gnu::always_inline]] inline void copyBytes(void* to, const void* from, uint32_t n) {
  auto* d = static_cast<unsigned char*>(to);
  const auto* s = static_cast<const unsigned char*>(from);
  if (n > 64) {
    std::memcpy(d, s, n);
  } else if (n >= 16) {
    for (uint32_t i = 0; i + 16 < n; i += 16) std::memcpy(d + i, s + i, 16);
    std::memcpy(d + n - 16, s + n - 16, 16);  // the last piece, overlapping
  } else if (n >= 8) {
    std::memcpy(d, s, 8);
    std::memcpy(d + n - 8, s + n - 8, 8);
  } else if (n >= 4) {
    std::memcpy(d, s, 4);
    std::memcpy(d + n - 4, s + n - 4, 4);
  } else {
    for (uint32_t i = 0; i < n; ++i) d[i] = s[i];
  }
}

// a message into every queue and the history (under ch.m); `broker`: copy it out when offered.
// Inline: every publish passes here
[[gnu::always_inline]] inline void deliver(LocalChannel& ch, LocalChunk* c, bool broker) {
  c->refs = static_cast<uint32_t>(ch.queues.size()) + (ch.history ? 1 : 0);
  for (auto* q : ch.queues) {
    if (q->q.size() >= q->capacity) {
      unref(ch, q->q.front());
      q->q.pop_front();
    }
    q->q.push_back(c);
    q->counted();
    if (q->notifies) q->notify();
  }
  if (ch.history) {
    ch.kept.push_back(c);
    if (ch.kept.size() > ch.history) {
      unref(ch, ch.kept.front());
      ch.kept.pop_front();
    }
  }
  if (broker && ch.out) toBroker(ch, *c);
  if (c->refs == 0) toFree(ch, c);
}

// what other processes published on a listened channel, into its queues (under ch.m)
void pull(LocalChannel& ch) {
  checkStillAttached();
  while (true) {
    auto r = ch.in->take();
    if (r.has_error()) return;
    const void* p = r.value();
    const auto* h = iox::mepoo::ChunkHeader::fromUserPayload(p);
    const auto* m = static_cast<const ChunkMeta*>(h->userHeader());
    ChunkMeta meta = h->userHeaderSize() >= sizeof(ChunkMeta) && m->magic == ChunkMeta::kMagic
                         ? *m
                         : ChunkMeta{-1, 0, h->userPayloadSize(), 0};
    meta.used = std::min(meta.used, h->userPayloadSize());
    LocalChunk* c = loanLocked(ch, meta.used);
    std::memcpy(c->payload(), p, meta.used);
    c->meta = meta;
    ch.in->release(p);
    deliver(ch, c, false);  // its subscribers elsewhere have it from the publisher itself
  }
}

// the listener's thread: another process published on a channel a queue waits on
void onChannelData(iox::popo::UntypedSubscriber* const, LocalChannel* const ch) {
  ChannelGuard lock(*ch);
  if (ch->in) pull(*ch);
}

void onSubData(iox::popo::UntypedSubscriber* const, Bus::Sub::Impl* const s) {
  if (s->notify) s->notify();
}

// under ch.m: a channel with a waiting queue hears of what comes through the broker at once
void hearIn(LocalChannel& ch, iox::popo::Listener& listener) {
  if (!ch.in || ch.in_heard) return;
  bool waiting = false;
  for (auto* q : ch.queues) waiting |= q->notifies;
  if (!waiting) return;
  auto r = listener.attachEvent(*ch.in, iox::popo::SubscriberEvent::DATA_RECEIVED,
                                iox::popo::createNotificationCallback(onChannelData, ch));
  if (r.has_error()) return;  // the listener is full (128 events): the channel is pulled on take as before
  ch.listener = &listener;
  ch.in_heard = true;
}

}  // namespace

bool Bus::Sub::onArrival(std::function<void()> fn) {
  if (auto* q = impl_->local.get()) {
    ChannelGuard lock(*q->ch);
    q->notify = std::move(fn);
    q->notifies = static_cast<bool>(q->notify);
    if (q->ch->in && bus_) hearIn(*q->ch, bus_->impl_->arrivals());
    return !q->ch->in || q->ch->in_heard;
  }
  impl_->notify = std::move(fn);
  if (impl_->listener || !bus_) return impl_->listener != nullptr;
  auto& listener = bus_->impl_->arrivals();
  auto r = listener.attachEvent(*impl_->sub, iox::popo::SubscriberEvent::DATA_RECEIVED,
                                iox::popo::createNotificationCallback(onSubData, *impl_));
  if (!r.has_error()) impl_->listener = &listener;
  return impl_->listener != nullptr;
}

LocalChannel::~LocalChannel() {
  // with the broker gone its condition variables are destroyed: a detach (the subscriber's own,
  // in its destructor, too) would be fatal, and the listener will not call back again: the
  // subscriber is left to the process's end, which is near
  if (in_heard && listener && in && !arrivalsStopped()) {
    if (brokerRunning())
      listener->detachEvent(*in, iox::popo::SubscriberEvent::DATA_RECEIVED);
    else
      (void)in.release();
  }
  std::vector<LocalChunk*> all;
  for (LocalChunk* c = free; c; c = c->next_free) all.push_back(c);
  for (size_t i = 0; i < kept.size(); ++i)
    if (--kept[i]->refs == 0) all.push_back(kept[i]);
  kept.clear();
  for (auto* c : all) freeChunk(c);
  out.reset();
  in.reset();
}

Bus::Sub::Impl::~Impl() {
  if (listener && sub && !arrivalsStopped()) {
    if (brokerRunning())  // as in ~LocalChannel: with the broker gone, leave it to the process's end
      listener->detachEvent(*sub, iox::popo::SubscriberEvent::DATA_RECEIVED);
    else
      (void)sub.release();
  }
  if (!local) return;
  auto& ch = *local->ch;
  ChannelGuard lock(ch);
  for (size_t i = 0; i < local->q.size(); ++i) unref(ch, local->q[i]);
  local->q.clear();
  local->counted();
  ch.queues.erase(local.get());
  countReaders(ch);
}

Bus::Impl::~Impl() {
  // local channels (and the broker ports they hold) go first, then the listener, the runtime,
  // the broker, its memory
  channels.clear();
  discovery.reset();
  listener.reset();
  single.reset();
  roudi.reset();
  components.reset();
}

std::shared_ptr<LocalChannel> Bus::Impl::channel(const std::string& topic, const std::string& type) {
  std::lock_guard<std::mutex> lock(m);
  auto& ch = channels[topic + " " + type];
  if (!ch) {
    ch = std::make_shared<LocalChannel>();
    ch->topic = topic;
    ch->type = type;
    ch->readers_changed = &readers_changed;
    ch->gate = gate;
  }
  return ch;
}

const std::atomic<uint64_t>& Bus::readersChanged() const {
  return impl_->readers_changed;
}

ChannelGate& Bus::gate() {
  return *impl_->gate;
}

Result<std::shared_ptr<LocalChannel>> Bus::Impl::find(const std::string& topic, const std::string& type) {
  std::lock_guard<std::mutex> lock(m);
  auto it = channels.find(topic + " " + type);
  if (it != channels.end()) return it->second;
  return refuse("no channel " + topic + " of type " + type + " in this host");
}

std::unique_ptr<Bus::Pub> Bus::advertise(const std::string& topic, const std::string& type, uint32_t history,
                                         uint32_t max_size) {
  if (!impl_->host) return advertiseBroker(topic, type, history);
  // a local channel takes the names the broker would (it may be offered there later)
  if (auto n = toServiceName(topic, type); !n) throw Error("channel " + topic + ": " + n.why());
  auto p = std::unique_ptr<Pub>(new Pub());
  p->impl_ = std::make_unique<Pub::Impl>();
  p->impl_->ch = impl_->channel(topic, type);
  p->local_ = p->impl_->ch.get();
  ChannelGuard lock(*p->impl_->ch);
  p->impl_->ch->history = std::max(p->impl_->ch->history, std::min<uint32_t>(history, kMaxHistory));
  p->impl_->ch->max_size = std::max(p->impl_->ch->max_size, max_size);
  ++p->impl_->ch->publishers;
  return p;
}

std::unique_ptr<Bus::Pub> Bus::advertiseBroker(const std::string& topic, const std::string& type, uint32_t history) {
  auto p = std::unique_ptr<Pub>(new Pub());
  p->impl_ = std::make_unique<Pub::Impl>();
  p->impl_->pub = brokerPublisher(topic, type, history);
  return p;
}

std::unique_ptr<Bus::Sub> Bus::subscribeBroker(const std::string& topic, const std::string& type, uint32_t queue,
                                               uint32_t history_request) {
  auto s = std::unique_ptr<Sub>(new Sub());
  s->bus_ = this;
  s->impl_ = std::make_unique<Sub::Impl>();
  s->impl_->sub = brokerSubscriber(topic, type, queue, history_request);
  return s;
}

std::unique_ptr<Bus::Sub> Bus::subscribe(const std::string& topic, const std::string& type, uint32_t queue,
                                         uint32_t history_request) {
  if (!impl_->host) return subscribeBroker(topic, type, queue, history_request);
  if (auto n = toServiceName(topic, type); !n) throw Error("channel " + topic + ": " + n.why());
  auto s = std::unique_ptr<Sub>(new Sub());
  s->bus_ = this;
  s->impl_ = std::make_unique<Sub::Impl>();
  auto q = std::make_unique<LocalQueue>();
  q->ch = impl_->channel(topic, type);
  q->chan = q->ch.get();
  q->capacity = std::clamp<uint32_t>(queue, 1, kMaxQueue);
  auto& ch = *q->ch;
  ChannelGuard lock(ch);
  // a late subscriber gets the newest of what the channel keeps, as iceoryx's history request
  size_t n_hist = std::min<size_t>({history_request, kMaxHistory, ch.kept.size(), q->capacity});
  for (size_t i = ch.kept.size() - n_hist; i < ch.kept.size(); ++i) {
    ++ch.kept[i]->refs;
    q->q.push_back(ch.kept[i]);
  }
  q->counted();
  ch.queues.push_back(q.get());
  countReaders(ch);
  s->local_ = q.get();
  s->impl_->local = std::move(q);
  return s;
}

void Bus::setOfferRoom(std::map<uint32_t, uint32_t> per_class, uint32_t publishers, uint32_t subscribers) {
  std::lock_guard<std::mutex> lock(impl_->m);
  impl_->room = std::move(per_class);
  impl_->pub_room = publishers;
  impl_->sub_room = subscribers;
}

size_t Bus::offeredCount() const {
  std::lock_guard<std::mutex> lock(impl_->m);
  return impl_->offered;
}

Result<void> Bus::offer(const std::string& topic, const std::string& type, uint32_t max_hz) {
  auto found = impl_->find(topic, type);
  if (!found) return refuse(found.why());
  auto ch = *found;
  int64_t interval = max_hz ? 1000000000LL / max_hz : 0;
  uint32_t cls = 0, history = 0;
  {
    ChannelGuard lock(*ch);
    if (ch->out) {
      // the most any asker wants: one that wants every message has them all from now on
      ch->out_interval_ns = std::min(ch->out_interval_ns, interval);
      return {};
    }
    if (ch->publishers == 0) return refuse("no publisher of " + topic + " in this host");
    // the chunk class of its messages (the host loans every chunk at the channel's max_size)
    cls = chunkClass(ch->max_size);
    history = ch->history;
  }
  uint32_t room_class = 0;
  {
    std::lock_guard<std::mutex> lock2(impl_->m);
    if (impl_->offered >= impl_->pub_room) {
      return refuse("the broker's " + std::to_string(kMaxPublishers) + " publisher ports leave room for " +
                    std::to_string(impl_->pub_room) + " channels offered to other processes, all taken");
    }
    auto room = impl_->room.lower_bound(cls);
    if (room == impl_->room.end() || impl_->offered_per_class[room->first] >= room->second) {
      return refuse("the broker's pools keep room for " +
                    std::to_string(room == impl_->room.end() ? 0u : room->second) + " channels of " +
                    std::to_string(cls) + "-byte chunks offered to other processes, all taken");
    }
    ++impl_->offered;
    ++impl_->offered_per_class[room->first];
    room_class = room->first;
  }
  // the broker's port is made outside the channel's lock (and so outside the gate a solo tick
  // waits at): it takes a while. A latched channel keeps its history for late joiners; any
  // other keeps none: a copy kept there while nobody listened would be stale when a tool next
  // asks (echo -n 1 printed odometry seconds old), so a tool gets the next message, as rostopic does
  auto out = brokerPublisher(topic, type, history);
  ChannelGuard lock(*ch);
  if (ch->out) {
    // offered meanwhile (by another asker): the room taken goes back
    std::lock_guard<std::mutex> lock2(impl_->m);
    --impl_->offered;
    --impl_->offered_per_class[room_class];
    ch->out_interval_ns = std::min(ch->out_interval_ns, interval);
    return {};
  }
  ch->out_interval_ns = interval;
  ch->out_class = room_class;
  ch->out = std::move(out);
  countReaders(*ch);
  // what a late joiner would have had: the newest messages the channel keeps
  for (size_t i = 0; i < ch->kept.size(); ++i) toBroker(*ch, *ch->kept[i]);
  return {};
}

Result<void> Bus::listen(const std::string& topic, const std::string& type) {
  auto found = impl_->find(topic, type);
  if (!found) return refuse(found.why());
  auto ch = *found;
  {
    ChannelGuard lock(*ch);
    if (ch->in) return {};
  }
  {
    std::lock_guard<std::mutex> lock2(impl_->m);
    if (impl_->listened >= impl_->sub_room) {
      return refuse("the broker's subscriber ports leave room for " + std::to_string(impl_->sub_room) +
                    " channels other processes publish on, all taken");
    }
    ++impl_->listened;
  }
  auto in = brokerSubscriber(topic, type, kMaxQueue, 1);  // outside the lock, as offer's port
  ChannelGuard lock(*ch);
  if (ch->in) {
    std::lock_guard<std::mutex> lock2(impl_->m);
    --impl_->listened;
    return {};
  }
  ch->in = std::move(in);
  hearIn(*ch, impl_->arrivals());
  return {};
}

Bus::Pub::~Pub() {
  if (impl_ && impl_->ch) {
    ChannelGuard lock(*impl_->ch);
    --impl_->ch->publishers;  // the channel keeps its history for later subscribers
  }
}

void* Bus::Pub::loan(LocalChannel* ch, uint32_t size) {
  ChannelGuard lock(*ch);
  return loanLocked(*ch, size)->payload();
}

void Bus::Pub::publish(LocalChannel* ch, uint64_t& seq, void* payload, uint32_t used, int64_t sim_time_ns) {
  LocalChunk* c = LocalChunk::of(payload);
  c->meta = ChunkMeta{sim_time_ns, seq++, used, ChunkMeta::kMagic};
  ChannelGuard lock(*ch);
  deliver(*ch, c, true);
}

void Bus::Pub::publishCopy(LocalChannel* ch, uint64_t& seq, const void* data, uint32_t size, uint32_t capacity,
                           int64_t sim_time_ns) {
  ChunkMeta meta{sim_time_ns, seq++, size, ChunkMeta::kMagic};
  ChannelGuard lock(*ch);
  LocalChunk* c = loanLocked(*ch, std::max(capacity, size));
  copyBytes(c->payload(), data, size);
  c->meta = meta;
  deliver(*ch, c, true);
}

Result<void*> Bus::Pub::loan(uint32_t size) {
  if (LocalChannel* ch = local_) return loan(ch, size);
  checkStillAttached();
  auto r = impl_->pub->loan(size, 8, sizeof(ChunkMeta), alignof(ChunkMeta));
  if (r.has_error())
    return refuse("no free chunk of " + std::to_string(size) + " bytes (the memory pool is exhausted)");
  return r.value();
}

void Bus::Pub::publish(void* payload, uint32_t used, int64_t sim_time_ns) {
  if (LocalChannel* ch = local_) {
    publish(ch, seq_, payload, used, sim_time_ns);
    return;
  }
  ChunkMeta meta{sim_time_ns, seq_++, used, ChunkMeta::kMagic};
  checkStillAttached();
  *static_cast<ChunkMeta*>(iox::mepoo::ChunkHeader::fromUserPayload(payload)->userHeader()) = meta;
  impl_->pub->publish(payload);
}

Result<void> Bus::Pub::publishCopy(const void* data, uint32_t size, uint32_t capacity, int64_t sim_time_ns) {
  if (LocalChannel* ch = local_) {
    publishCopy(ch, seq_, data, size, capacity, sim_time_ns);
    return {};
  }
  auto p = loan(std::max(capacity, size));
  if (!p) return refuse(p.why());
  std::memcpy(*p, data, size);
  publish(*p, size, sim_time_ns);
  return {};
}

void Bus::Pub::discard(void* payload) {
  if (impl_->ch) {
    ChannelGuard lock(*impl_->ch);
    toFree(*impl_->ch, LocalChunk::of(payload));
    return;
  }
  checkStillAttached();
  impl_->pub->release(payload);
}

bool Bus::Pub::hasSubscribers() const {
  if (LocalChannel* ch = local_) {
    ChannelGuard lock(*ch);
    return !ch->queues.empty() || (ch->out && ch->out->hasSubscribers());
  }
  checkStillAttached();
  return impl_->pub->hasSubscribers();
}

bool Bus::Pub::offered() const {
  if (!impl_->ch) return true;
  ChannelGuard lock(*impl_->ch);
  return impl_->ch->out != nullptr;
}

Bus::Sub::~Sub() = default;

namespace {
[[gnu::noinline, gnu::cold]] void zeroRest(void* out, uint32_t from, uint32_t size) {
  std::memset(static_cast<char*>(out) + from, 0, size - from);
}
[[gnu::always_inline]] inline void copyOut(void* out, uint32_t size, const void* payload, uint32_t used) {
  const uint32_t n = std::min(size, used);
  copyBytes(out, payload, n);
  if (n < size) zeroRest(out, n, size);  // a message shorter than the taker's type
}
}  // namespace

bool Bus::Sub::take(LocalQueue* q, const void** payload, ChunkMeta* meta) {
  auto& ch = *q->chan;
  ChannelGuard lock(ch);
  if (q->q.empty() && ch.in) pull(ch);
  if (q->q.empty()) return false;
  LocalChunk* c = q->q.front();
  q->q.pop_front();
  q->counted();
  *payload = c->payload();
  *meta = c->meta;
  return true;  // its reference passes to the taker until release
}

bool Bus::Sub::take(const void** payload, ChunkMeta* meta) {
  if (LocalQueue* q = local_) return take(q, payload, meta);
  checkStillAttached();
  auto r = impl_->sub->take();
  if (r.has_error()) return false;
  *payload = r.value();
  const auto* h = iox::mepoo::ChunkHeader::fromUserPayload(*payload);
  const auto* m = static_cast<const ChunkMeta*>(h->userHeader());
  if (h->userHeaderSize() >= sizeof(ChunkMeta) && m->magic == ChunkMeta::kMagic) {
    *meta = *m;
  } else {
    // a chunk from a non-catsim publisher: no sim time known
    *meta = ChunkMeta{-1, 0, h->userPayloadSize(), 0};
  }
  return true;
}

bool Bus::Sub::takeCopy(LocalQueue* q, void* out, uint32_t size, bool latest, ChunkMeta* meta) {
  auto& ch = *q->chan;
  ChannelGuard lock(ch);
  // the newest: what other processes sent too
  if (ch.in && (latest || q->q.empty())) pull(ch);
  if (q->q.empty()) return false;
  if (latest)
    while (q->q.size() > 1) {
      unref(ch, q->q.front());
      q->q.pop_front();
    }
  LocalChunk* c = q->q.front();
  q->q.pop_front();
  q->counted();
  *meta = c->meta;
  copyOut(out, size, c->payload(), c->meta.used);
  unref(ch, c);
  return true;
}

bool Bus::Sub::takeCopy(void* out, uint32_t size, bool latest, ChunkMeta* meta) {
  if (LocalQueue* q = local_) return takeCopy(q, out, size, latest, meta);
  const void* p = nullptr;
  if (!take(&p, meta)) return false;
  if (latest) {
    const void* newer = nullptr;
    ChunkMeta m;
    while (take(&newer, &m)) {
      release(p);
      p = newer;
      *meta = m;
    }
  }
  copyOut(out, size, p, meta->used);
  release(p);
  return true;
}

void Bus::Sub::release(LocalQueue* q, const void* payload) {
  ChannelGuard lock(*q->chan);
  unref(*q->chan, LocalChunk::of(payload));
}

void Bus::Sub::release(const void* payload) {
  if (LocalQueue* q = local_) {
    release(q, payload);
    return;
  }
  checkStillAttached();
  impl_->sub->release(payload);
}

void Bus::Pub::hotLines(std::vector<const void*>& out) const {
  LocalChannel* ch = local_;
  if (!ch) {
    out.push_back(this);
    return;
  }
  ChannelGuard lock(*ch);
  out.push_back(ch);
  if (ch->queues.outside()) out.push_back(ch->queues.outside());
  for (auto* q : ch->queues) {
    out.push_back(q);
    if (q->q.slots()) out.push_back(q->q.slots());
  }
  if (ch->free) {
    out.push_back(ch->free);  // the chunk the next loan takes
    out.push_back(ch->free->payload());
  }
}

void Bus::Sub::hotLines(std::vector<const void*>& out) const {
  LocalQueue* q = local_;
  if (!q) out.push_back(this);
  if (!q) return;
  ChannelGuard lock(*q->ch);
  out.push_back(q);
  out.push_back(q->chan);
  if (q->q.slots()) out.push_back(q->q.slots());
}

const std::atomic<uint32_t>* Bus::Sub::waiting() const {
  return local_ ? &local_->waiting : nullptr;
}

bool Bus::Sub::connected() const {
  if (impl_->local) return true;
  checkStillAttached();
  return impl_->sub->getSubscriptionState() == iox::SubscribeState::SUBSCRIBED;
}

}  // namespace catsim::core
