// Writes MCAP files with the reference writer (@mcap/core) from the CDR messages make_logs.py prepared:
// uncompressed chunks, zstd chunks (@foxglove/wasm-zstd; and the zstd tool reading a pipe, which writes frames
// without their content size, as rosbag2's streaming compressor does) and lz4 frame chunks (lz4js), plus an
// unchunked file.
// Usage: node write_mcap.cjs NODE_MODULES_DIR INPUT.bin OUT_PREFIX
const path = require("path");
const fs = require("fs");
const modules = path.resolve(process.argv[2]);
const { McapWriter } = require(path.join(modules, "@mcap/core"));
const zstd = require(path.join(modules, "@foxglove/wasm-zstd"));
const lz4 = require(path.join(modules, "lz4js"));
const { execFileSync } = require("child_process");

function parse(buffer) {
  let at = 0;
  const u8 = () => buffer.readUInt8((at += 1) - 1);
  const u16 = () => buffer.readUInt16LE((at += 2) - 2);
  const u32 = () => buffer.readUInt32LE((at += 4) - 4);
  const u64 = () => buffer.readBigUInt64LE((at += 8) - 8);
  const str = () => { const n = u16(); return buffer.toString("utf8", (at += n) - n, at); };
  const topics = [];
  for (let n = u8(); n > 0; --n) topics.push({ name: str(), type: str() });
  const messages = [];
  while (at < buffer.length) {
    const topic = u8(), time = u64(), length = u32();
    messages.push({ topic, time, data: buffer.subarray(at, (at += length)) });
  }
  return { topics, messages };
}

class MemoryWritable {
  constructor() { this.parts = []; this.size = 0n; }
  async write(buffer) { this.parts.push(Buffer.from(buffer)); this.size += BigInt(buffer.byteLength); }
  position() { return this.size; }
}

async function write(file, input, options) {
  const writable = new MemoryWritable();
  const writer = new McapWriter({ writable, chunkSize: 64 * 1024, ...options });
  await writer.start({ profile: "ros2", library: "imutk test data" });
  const channels = [];
  for (const topic of input.topics) {
    const schemaId = await writer.registerSchema({ name: topic.type, encoding: "ros2msg", data: new Uint8Array() });
    channels.push(await writer.registerChannel({ topic: topic.name, schemaId, messageEncoding: "cdr", metadata: new Map() }));
  }
  let sequence = 0;
  for (const m of input.messages)
    await writer.addMessage({ channelId: channels[m.topic], sequence: sequence++, logTime: m.time, publishTime: m.time, data: m.data });
  await writer.end();
  fs.writeFileSync(file, Buffer.concat(writable.parts));
}

(async () => {
  await zstd.isLoaded;
  const input = parse(fs.readFileSync(process.argv[3]));
  const prefix = process.argv[4];
  await write(prefix + "_none.mcap", input, {});
  await write(prefix + "_unchunked.mcap", input, { useChunks: false });
  await write(prefix + "_zstd.mcap", input, { compressChunk: (data) => ({ compression: "zstd", compressedData: zstd.compress(data, 3) }) });
  await write(prefix + "_zstd_streamed.mcap", input, {
    compressChunk: (data) => ({ compression: "zstd", compressedData: execFileSync("zstd", ["-q", "-c"], { input: Buffer.from(data) }) }) });
  await write(prefix + "_lz4.mcap", input, { compressChunk: (data) => ({ compression: "lz4", compressedData: lz4.compress(data) }) });
})().catch((error) => { console.error(error); process.exit(1); });
