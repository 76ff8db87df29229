// Reads an MCAP file with upstream code we did not write: @mcap/core's streaming reader (every record,
// every chunk decompressed by fzstd, CRCs validated) and its indexed reader (summary, chunk indexes,
// message indexes), and decodes every message's CDR against its channel's embedded omgidl schema with
// @foxglove/omgidl-parser + @foxglove/omgidl-serialization (what Foxglove uses).
// ROS-typed channels (schema encoding ros2msg): decoded by the schema text in the file with Foxglove's ROS
// packages (@foxglove/rosmsg parses the concatenated .msg definition, @foxglove/rosmsg2-serialization reads
// the ROS 2 CDR by it), what Foxglove does with a rosbag2 MCAP. With --ros2-idl FILE every such message is
// decoded a second time by the omgidl decoder against the ROS 2 types' IDL (idl/ros2, concatenated without
// the preprocessor lines; the DDS name ROS puts on the wire: sensor_msgs/msg/Image ->
// sensor_msgs::msg::dds_::Image_) and both results must be equal: the ros2msg text and the IDL the bridge
// publishes describe the same bytes.
// Usage: node mcap_check.cjs [--no-decode] [--ros2-idl FILE] NODE_MODULES_DIR FILE.mcap. Prints one JSON object; exit 0 only when every
// message was read both ways and decoded. Any failure to load a module is a failure (exit 2), not a skip.
"use strict";
const path = require("path");
const fs = require("fs");

function fail(code, msg) {
  console.log(JSON.stringify({ ok: false, error: msg }));
  process.exit(code);
}

const args = process.argv.slice(2);
const noDecode = args.includes("--no-decode");  // container only (payloads that are not CDR)
let ros2Idl = null;
const rest = [];
for (let i = 0; i < args.length; ++i) {
  if (args[i] === "--no-decode") continue;
  if (args[i] === "--ros2-idl") { ros2Idl = args[++i]; continue; }
  rest.push(args[i]);
}
const [modules, file] = rest;
if (!modules || !file) fail(2, "usage: node mcap_check.cjs NODE_MODULES_DIR FILE.mcap");
let mcap, fzstd, omgidlParser, omgidlSer, rosmsg, rosmsg2Ser;
try {
  mcap = require(path.join(modules, "@mcap/core"));
  fzstd = require(path.join(modules, "fzstd"));
  omgidlParser = require(path.join(modules, "@foxglove/omgidl-parser"));
  omgidlSer = require(path.join(modules, "@foxglove/omgidl-serialization"));
  rosmsg = require(path.join(modules, "@foxglove/rosmsg"));
  rosmsg2Ser = require(path.join(modules, "@foxglove/rosmsg2-serialization"));
} catch (e) {
  fail(2, "cannot load the upstream readers: " + e.message);
}

// one decoded message as comparable text (typed arrays as arrays, 64-bit integers as numbers, inf/NaN named)
const normalized = (msg) =>
  JSON.stringify(msg, (k, v) =>
    ArrayBuffer.isView(v) ? Array.from(v) : typeof v === "bigint" ? Number(v) : typeof v === "number" && !isFinite(v) ? String(v) : v);

const decompressHandlers = {
  zstd: (buffer, size) => fzstd.decompress(buffer, new Uint8Array(Number(size))),
};

async function main() {
  const data = fs.readFileSync(file);
  // 1. the streaming reader: every record in file order, CRCs validated
  const stream = new mcap.McapStreamReader({ decompressHandlers, validateCrcs: true });
  stream.append(data);
  const schemas = new Map();
  const channels = new Map();
  const decoders = new Map();
  const perTopic = {};
  let streamed = 0;
  let footer = false;
  let dataEnd = null;
  let decoded = 0;
  let decodedRos2 = 0;
  let decodedRos2ByIdl = 0;
  let ros2Defs = null;
  let rec;
  while ((rec = stream.nextRecord()) !== undefined) {
    switch (rec.type) {
      case "Schema": schemas.set(rec.id, rec); break;
      case "Channel": channels.set(rec.id, rec); break;
      case "DataEnd": dataEnd = rec.dataSectionCrc; break;
      case "Footer": footer = true; break;
      case "Message": {
        const ch = channels.get(rec.channelId);
        if (!ch) throw new Error(`message on unknown channel ${rec.channelId}`);
        let dec = decoders.get(ch.id);
        if (noDecode) {
          streamed += 1;
          decoded += 1;
          break;
        }
        if (!dec) {
          const schema = schemas.get(ch.schemaId);
          if (!schema) throw new Error(`channel ${ch.topic} has no schema`);
          if (schema.encoding === "ros2msg" && ch.messageEncoding === "cdr") {
            const parts = schema.name.split("/");
            if (parts.length !== 3 || parts[1] !== "msg") throw new Error(`channel ${ch.topic}: schema name ${schema.name} is not pkg/msg/Type`);
            const text = new TextDecoder().decode(schema.data);
            dec = new rosmsg2Ser.MessageReader(rosmsg.parse(text, { ros2: true }));
            dec.ros2 = true;
            if (ros2Idl !== null) {
              if (ros2Defs === null) ros2Defs = omgidlParser.parseIDL(fs.readFileSync(ros2Idl, "utf8"));
              dec.byIdl = new omgidlSer.MessageReader(`${parts[0]}::msg::dds_::${parts[2]}_`, ros2Defs);
            }
          } else if (schema.encoding !== "omgidl" || ch.messageEncoding !== "cdr") {
            throw new Error(`channel ${ch.topic}: schema ${schema.encoding} / messages ${ch.messageEncoding}, expected omgidl / cdr`);
          } else {
            const defs = omgidlParser.parseIDL(new TextDecoder().decode(schema.data));
            dec = new omgidlSer.MessageReader(schema.name, defs);
          }
          decoders.set(ch.id, dec);
        }
        const msg = dec.readMessage(rec.data);
        if (msg === undefined || msg === null || typeof msg !== "object") throw new Error(`${ch.topic}: decoded to nothing`);
        const t = (perTopic[ch.topic] ??= { messages: 0, sample: null });
        t.messages += 1;
        if (t.sample === null) {
          // a few scalar fields of the first message, for the test to compare with what was sent
          t.sample = {};
          if (msg.header && msg.header.frame_id !== undefined) t.sample["header.frame_id"] = msg.header.frame_id;
          for (const [k, v] of Object.entries(msg)) {
            if (typeof v === "number" || typeof v === "string" || typeof v === "boolean") t.sample[k] = v;
            else if (typeof v === "bigint") t.sample[k] = Number(v);
            else if (Array.isArray(v) || ArrayBuffer.isView(v)) t.sample[k + ".length"] = v.length;
          }
        }
        decoded += 1;
        if (dec.ros2) decodedRos2 += 1;
        if (dec.byIdl) {
          const again = normalized(dec.byIdl.readMessage(rec.data));
          if (again !== normalized(msg)) {
            throw new Error(`${ch.topic}: the ros2msg schema and the IDL decode message ${rec.sequence} differently:\n` +
                            normalized(msg).slice(0, 400) + "\n" + again.slice(0, 400));
          }
          decodedRos2ByIdl += 1;
        }
        streamed += 1;
        break;
      }
      default: break;
    }
  }
  if (!stream.done()) throw new Error("the streaming reader did not reach the end of the file");
  if (!footer) throw new Error("no Footer");
  // 2. the indexed reader: summary, chunk indexes, message indexes
  const readable = {
    size: async () => BigInt(data.length),
    read: async (offset, length) => data.subarray(Number(offset), Number(offset + length)),
  };
  const indexed = await mcap.McapIndexedReader.Initialize({ readable, decompressHandlers });
  let viaIndex = 0;
  let lastLog = -1n;
  for await (const m of indexed.readMessages()) {
    if (m.logTime < lastLog) throw new Error("the indexed reader returned messages out of log-time order");
    lastLog = m.logTime;
    viaIndex += 1;
  }
  const stats = indexed.statistics;
  const out = {
    ok: streamed === viaIndex && decoded === streamed && stats && Number(stats.messageCount) === streamed,
    reader: "@mcap/core " + require(path.join(modules, "@mcap/core/package.json")).version,
    messages: streamed,
    messages_indexed: viaIndex,
    decoded,
    decoded_ros2_by_schema: decodedRos2,
    decoded_ros2_by_idl: decodedRos2ByIdl,
    statistics_messages: stats ? Number(stats.messageCount) : null,
    chunks: indexed.chunkIndexes.length,
    channels: channels.size,
    schemas: schemas.size,
    data_section_crc: dataEnd,
    profile: indexed.header.profile,
    library: indexed.header.library,
    topics: perTopic,
  };
  console.log(JSON.stringify(out));
  process.exit(out.ok ? 0 : 1);
}

main().catch((e) => fail(1, e && e.stack ? e.stack : String(e)));
