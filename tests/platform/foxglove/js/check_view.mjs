// An independent client of `naoloop view`, built on Foxglove's own libraries as a user's Foxglove
// would be: @foxglove/ws-protocol's FoxgloveClient over `ws`, raw channels decoded with
// @foxglove/omgidl-serialization from the IDL the server advertises, native channels parsed as
// the JSON of their Foxglove schemas.
//
//   node check_view.mjs decode  URL ROBOT   lists the channels, subscribes, decodes a joint state,
//                                           a camera image (raw and native), the corners, the
//                                           field scene and the calibration progress
//   node check_view.mjs hostile URL         malformed JSON, an unknown op, a client advertise, a
//                                           binary publish, a subscription to no channel; then a
//                                           real subscription still delivers
//   node check_view.mjs limit   URL N       N clients connect, one more is refused
//   node check_view.mjs slow    URL COUNT   a client subscribes to the camera images and never reads
//                                           again; another receives COUNT images meanwhile
//   node check_view.mjs plain   URL         a WebSocket client that does not ask for the protocol's
//                                           subprotocol is answered with HTTP 400
//
// Prints one JSON document; exit 0 when it got everything it waits for, 1 otherwise (a bound of
// SAFETY_MS ends a wait that would never finish), 2 on bad usage.
import wsProtocol from "@foxglove/ws-protocol";
import { parseIDL } from "@foxglove/omgidl-parser";
import { MessageReader } from "@foxglove/omgidl-serialization";
import WebSocket from "ws";

const { FoxgloveClient } = wsProtocol;
const SUBPROTOCOL = FoxgloveClient.SUPPORTED_SUBPROTOCOL;
const SAFETY_MS = 60000;

function usage() {
  process.stderr.write("usage: node check_view.mjs decode URL ROBOT | hostile URL | limit URL N | slow URL COUNT | plain URL\n");
  process.exit(2);
}

function finish(result, ok) {
  process.stdout.write(JSON.stringify({ ok, ...result }, (k, v) => (typeof v === "bigint" ? v.toString() : v)) + "\n");
  process.exit(ok ? 0 : 1);
}

function safetyBound(result, what) {
  setTimeout(() => finish({ ...result, error: `gave up waiting for ${what()}` }, false), SAFETY_MS).unref();
}

function connect(url) {
  return new FoxgloveClient({ ws: new WebSocket(url, [SUBPROTOCOL]) });
}

function bytesOf(data) {
  return new Uint8Array(data.buffer, data.byteOffset, data.byteLength);
}

function cdrDecoder(channel) {
  return new MessageReader(channel.schemaName, parseIDL(channel.schema));
}

// --- decode ---
function decode(url, robot) {
  const result = { channels: [], decoded: {} };
  const wanted = {
    joint_state: "naoloop/joint_state",
    camera_image: "naoloop/camera_image",
    image: `foxglove/camera/${robot}/top/image`,
    corners: `foxglove/camera/${robot}/top/corners`,
    field: "foxglove/field",
    progress: "foxglove/calibration/progress",
  };
  const missing = () => Object.keys(wanted).filter((k) => !(k in result.decoded));
  safetyBound(result, () => `${missing().join(", ")} (channels: ${result.channels.map((c) => c.topic).join(", ")})`);
  const client = connect(url);
  const bySubscription = new Map();
  const subscribed = new Set();
  client.on("serverInfo", (info) => (result.server = info.name));
  client.on("advertise", (channels) => {
    for (const channel of channels) {
      result.channels.push({ topic: channel.topic, encoding: channel.encoding, schemaName: channel.schemaName,
                             schemaEncoding: channel.schemaEncoding });
      const key = Object.keys(wanted).find((k) => wanted[k] === channel.topic);
      if (key === undefined || subscribed.has(key)) continue;
      subscribed.add(key);
      const decoder = channel.encoding === "cdr" ? cdrDecoder(channel) : null;
      bySubscription.set(client.subscribe(channel.id), { key, channel, decoder });
    }
  });
  client.on("message", ({ subscriptionId, timestamp, data }) => {
    const s = bySubscription.get(subscriptionId);
    if (s === undefined || s.key in result.decoded) return;
    const message = s.decoder ? s.decoder.readMessage(bytesOf(data)) : JSON.parse(new TextDecoder().decode(data));
    if (s.decoder && message.robot_id !== robot) return;
    result.decoded[s.key] = summarise(s.key, message, timestamp);
    if (missing().length === 0) {
      client.close();
      finish(result, true);
    }
  });
}

function summarise(key, m, timestamp) {
  const base = { log_time_ns: timestamp };
  switch (key) {
    case "joint_state":
      return { ...base, robot_id: m.robot_id, sequence_number: m.sequence_number,
               position_rad: Array.from(m.position_rad) };
    case "camera_image":
      return { ...base, robot_id: m.robot_id, width_px: m.width_px, height_px: m.height_px, data_bytes: m.data.length };
    case "image": {
      const data = Buffer.from(m.data, "base64");
      return { ...base, encoding: m.encoding, width: m.width, height: m.height, step: m.step, frame_id: m.frame_id,
               data_bytes: data.length, first_bytes: Array.from(data.subarray(0, 4)), timestamp: m.timestamp };
    }
    case "corners":
      return { ...base, points: m.points[0].points, circles: m.circles.length, text: m.texts[0].text,
               timestamp: m.points[0].timestamp };
    case "field":
      return { ...base, entities: m.entities.map((e) => ({ id: e.id, frame_id: e.frame_id,
               texts: e.texts.map((t) => t.text), arrows: e.arrows.map((a) => a.pose.position),
               spheres: e.spheres.map((s) => s.pose.position), lines: e.lines.length })) };
    case "progress":
      return { ...base, robot_id: m.robot_id, state: m.state, samples_done: m.samples_done,
               samples_total: m.samples_total, progress: m.progress };
    default:
      return base;
  }
}

// --- hostile ---
function hostile(url) {
  const result = { statuses: [] };
  const sent = [
    "this is { not JSON",
    JSON.stringify({ op: "makeCoffee" }),
    JSON.stringify({ op: "advertise", channels: [{ id: 1, topic: "naoloop/joint_command", encoding: "cdr",
                                                   schemaName: "naoloop::msg::JointCommand" }] }),
    Buffer.from([0x01, 1, 0, 0, 0, 0xde, 0xad, 0xbe, 0xef]),
    JSON.stringify({ op: "subscribe", subscriptions: [{ id: 7, channelId: 99999 }] }),
  ];
  let delivered = false;
  safetyBound(result, () => `${sent.length} status messages and a delivery (got ${result.statuses.length}, delivered ${delivered})`);
  const ws = new WebSocket(url, [SUBPROTOCOL]);
  ws.binaryType = "arraybuffer";
  let jointChannel;
  const check = () => {
    if (result.statuses.length >= sent.length && delivered) {
      ws.close();
      finish(result, true);
    }
  };
  ws.on("message", (data, isBinary) => {
    if (isBinary) {
      const view = new DataView(data);
      if (view.getUint8(0) === 1 && view.getUint32(1, true) === 42) delivered = true;
      return check();
    }
    const message = JSON.parse(data.toString());
    if (message.op === "serverInfo") {
      for (const m of sent) ws.send(m);
    } else if (message.op === "status") {
      result.statuses.push({ level: message.level, message: message.message });
    } else if (message.op === "advertise") {
      const channel = message.channels.find((c) => c.topic === "naoloop/joint_state");
      if (channel !== undefined && jointChannel === undefined) {
        jointChannel = channel.id;
        ws.send(JSON.stringify({ op: "subscribe", subscriptions: [{ id: 42, channelId: jointChannel }] }));
      }
    }
    check();
  });
}

// --- limit ---
function limit(url, n) {
  const result = { admitted: 0 };
  safetyBound(result, () => `the refusal of client ${n + 1} (admitted ${result.admitted})`);
  const clients = [];
  const openOne = () => {
    const client = connect(url);
    clients.push(client);
    client.on("serverInfo", () => {
      result.admitted += 1;
      if (result.admitted === n) openExtra();
    });
  };
  const openExtra = () => {
    const ws = new WebSocket(url, [SUBPROTOCOL]);
    ws.on("message", (data, isBinary) => {
      if (isBinary) return;
      const message = JSON.parse(data.toString());
      if (message.op === "serverInfo") result.extra_got_server_info = true;
      if (message.op === "status") result.extra_status = { level: message.level, message: message.message };
    });
    ws.on("close", (code) => {
      result.extra_close_code = code;
      for (const c of clients) c.close();
      finish(result, result.extra_status !== undefined && !result.extra_got_server_info);
    });
  };
  for (let i = 0; i < n; ++i) openOne();
}

// --- slow ---
function slow(url, count) {
  const result = { received: 0 };
  safetyBound(result, () => `${count} images at the reading client (got ${result.received})`);
  const stalled = new WebSocket(url, [SUBPROTOCOL]);
  stalled.on("message", (data, isBinary) => {
    if (isBinary) return;
    const message = JSON.parse(data.toString());
    if (message.op !== "advertise") return;
    const channel = message.channels.find((c) => c.topic === "naoloop/camera_image");
    if (channel === undefined) return;
    stalled.send(JSON.stringify({ op: "subscribe", subscriptions: [{ id: 1, channelId: channel.id }] }));
    // Never read again: the kernel's buffers fill, then the server's queue for this client.
    stalled._socket.pause();
    startReader();
  });
  const startReader = () => {
    const client = connect(url);
    let subscription;
    client.on("advertise", (channels) => {
      const channel = channels.find((c) => c.topic === "naoloop/camera_image");
      if (channel !== undefined && subscription === undefined) subscription = client.subscribe(channel.id);
    });
    client.on("message", ({ subscriptionId }) => {
      if (subscriptionId !== subscription) return;
      result.received += 1;
      if (result.received === count) {
        client.close();
        stalled.terminate();
        finish(result, true);
      }
    });
  };
}

// --- plain ---
function plain(url) {
  const result = {};
  safetyBound(result, () => "the server's answer to a handshake without the subprotocol");
  const ws = new WebSocket(url);
  ws.on("unexpected-response", (request, response) => {
    result.status = response.statusCode;
    let body = "";
    response.on("data", (chunk) => (body += chunk));
    response.on("end", () => finish({ ...result, body }, response.statusCode === 400));
  });
  ws.on("open", () => finish({ ...result, opened: true }, false));
}

const [mode, url, arg] = process.argv.slice(2);
if (url === undefined) usage();
if (mode === "decode" && arg !== undefined) decode(url, arg);
else if (mode === "hostile") hostile(url);
else if (mode === "limit" && Number(arg) > 0) limit(url, Number(arg));
else if (mode === "slow" && Number(arg) > 0) slow(url, Number(arg));
else if (mode === "plain") plain(url);
else usage();
