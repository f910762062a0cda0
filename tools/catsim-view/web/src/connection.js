// The page's link to catsim-view: the Foxglove WebSocket protocol through its own
// client (@foxglove/ws-protocol), ROS 1 messages through @foxglove/rosmsg and
// @foxglove/rosmsg-serialization. Topics are subscribed by name; a handler gets
// each decoded message with its time (ns, a Number).
import { FoxgloveClient } from "@foxglove/ws-protocol";
import { parse } from "@foxglove/rosmsg";
import { MessageReader, MessageWriter } from "@foxglove/rosmsg-serialization";

export class Connection {
  constructor(url) {
    this.url = url;
    this.channels = new Map(); // topic -> {id, topic, schemaName, schema}
    this.readers = new Map(); // schemaName+schema -> MessageReader
    this.handlers = new Map(); // topic -> Map(key -> handler(msg, t_ns))
    this.subs = new Map(); // topic -> subscription id
    this.subTopic = new Map(); // subscription id -> topic
    this.onInfo = () => {};
    this.onTime = () => {};
    this.onChannels = () => {};
    this.onState = () => {};
    this.onStatus = () => {};
    this.onParameters = () => {};
    this.clientChannels = new Map(); // topic -> {id, writer}
    this.connect();
  }

  connect() {
    const ws = new WebSocket(this.url, [FoxgloveClient.SUPPORTED_SUBPROTOCOL]);
    this.client = new FoxgloveClient({ ws });
    this.client.on("open", () => this.onState("connected"));
    this.client.on("close", () => this.onState("closed"));
    this.client.on("error", () => {});
    this.client.on("serverInfo", (info) => this.onInfo(info));
    this.client.on("status", (s) => this.onStatus(s));
    this.client.on("parameterValues", (p) => this.onParameters(p.parameters));
    this.client.on("time", (t) => this.onTime(Number(t.timestamp)));
    this.client.on("advertise", (chans) => {
      for (const c of chans) this.channels.set(c.topic, c);
      for (const topic of this.handlers.keys()) this.trySubscribe(topic);
      this.onChannels();
    });
    this.client.on("unadvertise", (ids) => {
      for (const [topic, c] of this.channels) {
        if (!ids.includes(c.id)) continue;
        this.channels.delete(topic);
        const sid = this.subs.get(topic);
        if (sid !== undefined) this.subTopic.delete(sid);
        this.subs.delete(topic);
      }
      this.onChannels();
    });
    this.client.on("message", ({ subscriptionId, timestamp, data }) => {
      const topic = this.subTopic.get(subscriptionId);
      const hs = topic && this.handlers.get(topic);
      const c = topic && this.channels.get(topic);
      if (!hs || !c) return;
      const bytes = new Uint8Array(data.buffer, data.byteOffset, data.byteLength);
      const m = this.reader(c).readMessage(bytes);
      for (const h of hs.values()) h(m, Number(timestamp));
    });
  }

  reader(c) {
    const key = c.schemaName + "\n" + c.schema;
    let r = this.readers.get(key);
    if (!r) {
      r = new MessageReader(parse(c.schema, { ros2: false }));
      this.readers.set(key, r);
    }
    return r;
  }

  /// calls handler(message, t_ns) for every message of `topic` (now or once advertised);
  /// `key` names this handler among the topic's others
  subscribe(topic, key, handler) {
    if (!this.handlers.has(topic)) this.handlers.set(topic, new Map());
    this.handlers.get(topic).set(key, handler);
    this.trySubscribe(topic);
  }

  unsubscribe(topic, key) {
    const hs = this.handlers.get(topic);
    if (!hs) return;
    hs.delete(key);
    if (hs.size) return;
    this.handlers.delete(topic);
    const sid = this.subs.get(topic);
    if (sid === undefined) return;
    this.client.unsubscribe(sid);
    this.subs.delete(topic);
    this.subTopic.delete(sid);
  }

  trySubscribe(topic) {
    if (this.subs.has(topic) || !this.channels.has(topic)) return;
    const sid = this.client.subscribe(this.channels.get(topic).id);
    this.subs.set(topic, sid);
    this.subTopic.set(sid, topic);
  }

  /// publishes `msg` (an object) on `topic` as `schemaName`, whose definition is the
  /// advertised channel's (or `definition`)
  publish(topic, schemaName, msg, definition) {
    let c = this.clientChannels.get(topic);
    if (!c) {
      const def = this.channels.get(topic)?.schema ?? definition;
      if (!def) throw new Error(`no definition of ${schemaName} for ${topic}`);
      c = {
        id: this.client.advertise({ topic, encoding: "ros1", schemaName }),
        writer: new MessageWriter(parse(def, { ros2: false })),
      };
      this.clientChannels.set(topic, c);
    }
    this.client.sendMessage(c.id, c.writer.writeMessage(msg));
  }

  setParameters(params) {
    this.client.setParameters(params);
  }

  getParameters(names) {
    this.client.getParameters(names);
  }
}
