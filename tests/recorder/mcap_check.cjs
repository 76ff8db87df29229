// Reads an MCAP file with upstream code we did not write: @mcap/core's streaming reader (every record,
// every chunk decompressed by fzstd, CRCs validated) and its indexed reader (summary, chunk indexes,
// message indexes), and decodes every message's CDR against its channel's embedded omgidl schema with
// @foxglove/omgidl-parser + @foxglove/omgidl-serialization (what Foxglove uses).
// ROS-typed channels (schema encoding ros2msg): no ros2msg parser is vendored (@foxglove/rosmsg and
// @foxglove/rosmsg2-serialization are not in tests/third_party/npm), so with --ros2-idl FILE their CDR is
// decoded by the same omgidl decoder against the ROS 2 types' IDL (idl/ros2, concatenated without the
// preprocessor lines), by the DDS name ROS puts on the wire (sensor_msgs/msg/Image ->
// sensor_msgs::msg::dds_::Image_); the ros2msg text itself is checked by our own tests only. Without
// --ros2-idl a ros2msg channel is a failure.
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
let mcap, fzstd, omgidlParser, omgidlSer;
try {
  mcap = require(path.join(modules, "@mcap/core"));
  fzstd = require(path.join(modules, "fzstd"));
  omgidlParser = require(path.join(modules, "@foxglove/omgidl-parser"));
  omgidlSer = require(path.join(modules, "@foxglove/omgidl-serialization"));
} catch (e) {
  fail(2, "cannot load the upstream readers: " + e.message);
}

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
            if (ros2Idl === null) throw new Error(`channel ${ch.topic}: ros2msg schema and no --ros2-idl (no ros2msg parser vendored)`);
            if (ros2Defs === null) ros2Defs = omgidlParser.parseIDL(fs.readFileSync(ros2Idl, "utf8"));
            const parts = schema.name.split("/");
            if (parts.length !== 3 || parts[1] !== "msg") throw new Error(`channel ${ch.topic}: schema name ${schema.name} is not pkg/msg/Type`);
            dec = new omgidlSer.MessageReader(`${parts[0]}::msg::dds_::${parts[2]}_`, ros2Defs);
            dec.ros2 = true;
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
    decoded_ros2_by_idl: decodedRos2,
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
