#!/usr/bin/env node
// SPDX-License-Identifier: MIT
// Independent check of our MAVLink v2 codec with node-mavlink (pinned in package-lock.json):
//  1. interop_writer writes every message we send with known values; node-mavlink must split,
//     CRC-check and decode each one to exactly those values.
//  2. node-mavlink encodes the messages we receive (v2, trimmed, and one v1 frame) with garbage
//     between them; our parser (interop_writer mavlink-read) must decode them to the same values.
// Usage: node check_mavlink.cjs <interop_writer> <work dir>
'use strict';
const path = require('node:path');
const fs = require('node:fs');
const { execFileSync } = require('node:child_process');
const { Readable } = require('node:stream');

let mavlink;
try {
  mavlink = require('node-mavlink');
} catch (e) {
  console.error('check_mavlink: node-mavlink is not installed; run toolchain/bootstrap (npm ci in tests/interop)');
  process.exit(1);
}
const { MavLinkPacketSplitter, MavLinkPacketParser, MavLinkProtocolV1, MavLinkProtocolV2, minimal, common } = mavlink;
const REGISTRY = { ...minimal.REGISTRY, ...common.REGISTRY };

const [writer, workDir] = process.argv.slice(2);
if (!writer || !workDir) {
  console.error('usage: check_mavlink.cjs <interop_writer> <work dir>');
  process.exit(2);
}

let failures = 0;
function fail(msg) {
  failures++;
  console.error('FAIL: ' + msg);
}
const f32 = Math.fround;

// Compare a decoded message with expected values; numbers exact (floats given through f32()).
function expectFields(name, got, want) {
  for (const [k, v] of Object.entries(want)) {
    const g = got[k];
    if (Array.isArray(v)) {
      if (!Array.isArray(g) || g.length !== v.length || v.some((x, i) => g[i] !== x)) {
        fail(`${name}.${k}: got [${g}], want [${v}]`);
      }
    } else if (g !== v) {
      fail(`${name}.${k}: got ${g} (${typeof g}), want ${v} (${typeof v})`);
    }
  }
}

// The values interop_writer.cpp (write_mavlink) puts in, restated by hand.
const T = 1234567890123n;
const EXPECTED = [
  ['HEARTBEAT', 9, { customMode: (4 << 16) + (4 << 24), type: 1, autopilot: 12, baseMode: 161, systemStatus: 4, mavlinkVersion: 3 }],
  ['HIL_SENSOR', 62, { timeUsec: T, xacc: 0.125, yacc: -0.75, zacc: f32(-9.80665), xgyro: f32(0.01), ygyro: f32(-0.02),
    zgyro: f32(0.03), xmag: f32(0.21), ymag: 0, zmag: f32(0.42), absPressure: 1013.25, diffPressure: 0.5,
    pressureAlt: 488.5, temperature: 21.5, fieldsUpdated: 0x1fff, id: 0 }],
  ['HIL_GPS', 36, { timeUsec: T, lat: 473977418, lon: 85455939, alt: 488000, eph: 30, epv: 40, vel: 1500, vn: 1400,
    ve: -500, vd: -20, cog: 34000, fixType: 3, satellitesVisible: 10, id: 0, yaw: 0 }],
  ['HIL_STATE_QUATERNION', 64, { timeUsec: T, attitudeQuaternion: [f32(0.9238795), 0, 0, f32(0.3826834)],
    rollspeed: f32(0.1), pitchspeed: f32(-0.2), yawspeed: f32(0.3), lat: 473977418, lon: 85455939, alt: 488000,
    vx: 1400, vy: -500, vz: -20, indAirspeed: 1450, trueAirspeed: 1500, xacc: 10, yacc: -20, zacc: -1000 }],
  ['HIL_RC_INPUTS_RAW', 33, Object.assign({ timeUsec: T, rssi: 200 },
    Object.fromEntries(Array.from({ length: 12 }, (_, i) => [`chan${i + 1}Raw`, 1000 + 50 * i])))],
  ['RC_CHANNELS', 42, Object.assign({ timeBootMs: 123456, chancount: 18, rssi: 255 },
    Object.fromEntries(Array.from({ length: 18 }, (_, i) => [`chan${i + 1}Raw`, i === 7 ? 2000 : 1500])))],
  ['HIL_ACTUATOR_CONTROLS', 81, { timeUsec: T, flags: 1n, mode: 129,
    controls: [0.25, -0.25, 0.5, 0.75, -1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0] }],
  ['COMMAND_LONG', 32, { command: 511, targetSystem: 1, targetComponent: 1, confirmation: 0, _param1: 115,
    _param2: 5000, _param3: 0, _param4: 0, _param5: 0, _param6: 0, _param7: 0 }],
  ['COMMAND_ACK', 2, { command: 511, result: 0, progress: 0, resultParam2: 0, targetSystem: 0, targetComponent: 0 }],
  ['STATUSTEXT', 29, { severity: 4, text: 'failure: AIL_L stuck at 0.25', id: 0, chunkSeq: 0 }],
  ['STATUSTEXT', 54, { severity: 6, text: '0123456789abcdefghijABCDEFGHIJ0123456789abcdefghij', id: 7, chunkSeq: 1 }],
  ['NAMED_VALUE_FLOAT', 16, { timeBootMs: 1000, value: f32(3.14159), name: 'rcac_z_0' }],
];

function decodeAll(buffer) {
  return new Promise((resolve, reject) => {
    const splitter = new MavLinkPacketSplitter({}, { onCrcError: () => fail('node-mavlink reports a CRC error') });
    const packets = [];
    Readable.from([buffer]).pipe(splitter).pipe(new MavLinkPacketParser())
      .on('data', (p) => packets.push(p))
      .on('end', () => resolve({ packets, splitter }))
      .on('error', reject);
  });
}

async function weEncodeTheyDecode() {
  const file = path.join(workDir, 'interop_sample.mavlink');
  execFileSync(writer, ['mavlink-write', file], { stdio: 'inherit' });
  const bytes = fs.readFileSync(file);
  const { packets, splitter } = await decodeAll(bytes);
  if (splitter._invalidPackagesCount !== 0) fail(`node-mavlink rejected ${splitter._invalidPackagesCount} packets`);
  if (splitter._unknownPackagesCount !== 0) fail(`node-mavlink did not know ${splitter._unknownPackagesCount} packets`);
  if (packets.length !== EXPECTED.length) fail(`decoded ${packets.length} packets, want ${EXPECTED.length}`);
  let consumed = 0;
  packets.forEach((p, i) => {
    const [name, len, fields] = EXPECTED[i] || ['?', 0, {}];
    const clazz = REGISTRY[p.header.msgid];
    if (!clazz) return fail(`packet ${i}: unknown msgid ${p.header.msgid}`);
    if (clazz.MSG_NAME !== name) return fail(`packet ${i}: got ${clazz.MSG_NAME}, want ${name}`);
    if (p.header.magic !== 0xfd) fail(`${name}: not a v2 frame`);
    if (p.header.seq !== i) fail(`${name}: seq ${p.header.seq}, want ${i}`);
    if (p.header.sysid !== 1 || p.header.compid !== 1) fail(`${name}: sysid/compid ${p.header.sysid}/${p.header.compid}`);
    if (p.header.payloadLength !== len) fail(`${name}: payload length ${p.header.payloadLength}, want ${len} (trailing-zero trim)`);
    consumed += p.buffer.length;
    expectFields(name, p.protocol.data(p.payload, clazz), fields);
  });
  if (consumed !== bytes.length) fail(`packets cover ${consumed} of ${bytes.length} bytes`);
  console.log(`node-mavlink decoded ${packets.length} frames (${bytes.length} bytes) from our encoder`);
}

function theyEncodeWeDecode() {
  const v2 = new MavLinkProtocolV2(42, 200);
  const v1 = new MavLinkProtocolV1(42, 200);
  const act = new common.HilActuatorControls();
  act.timeUsec = 987654321012n;
  act.flags = 1n;
  act.mode = 129;
  act.controls = [0.5, -0.5, 0.25, 0.875, -0.125, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0];
  const hb = new minimal.Heartbeat();
  hb.customMode = 0; hb.type = 1; hb.autopilot = 12; hb.baseMode = 129; hb.systemStatus = 3; hb.mavlinkVersion = 3;
  const smi = new common.CommandLong();
  smi.command = 511; smi.targetSystem = 1; smi.targetComponent = 1; smi.confirmation = 0;
  smi._param1 = 115; smi._param2 = 5000; smi._param3 = 0; smi._param4 = 0; smi._param5 = 0; smi._param6 = 0; smi._param7 = 0;
  const ack = new common.CommandAck();
  ack.command = 511; ack.result = 4; ack.progress = 0; ack.resultParam2 = -7; ack.targetSystem = 9; ack.targetComponent = 8;
  const sensor = new common.HilSensor();
  Object.assign(sensor, { timeUsec: 5000n, xacc: 0, yacc: 0, zacc: -9.75, xgyro: 0, ygyro: 0, zgyro: 0, xmag: 0,
    ymag: 0, zmag: 0, absPressure: 1000.5, diffPressure: 0, pressureAlt: 0, temperature: 0, fieldsUpdated: 4095, id: 0 });
  const text = new common.StatusText();
  text.severity = 2; text.text = 'node says hi'; text.id = 0; text.chunkSeq = 0;
  const garbage = Buffer.from([0x00, 0x13, 0xfd, 0x05, 0xfe, 0x99]);  // includes false start bytes
  const stream = Buffer.concat([
    garbage, v2.serialize(act, 0), garbage, v1.serialize(hb, 1), v2.serialize(smi, 2), v2.serialize(ack, 3),
    v2.serialize(sensor, 4), garbage, v2.serialize(text, 5),
  ]);
  const file = path.join(workDir, 'interop_from_node.mavlink');
  fs.writeFileSync(file, stream);
  const out = execFileSync(writer, ['mavlink-read', file], { encoding: 'utf8' });
  const lines = out.trim().split('\n');
  const want = [
    '#93 v2 seq=0 sys=42 comp=200 len=81 HIL_ACTUATOR_CONTROLS time_usec=987654321012 flags=1 mode=129 controls=0.5,-0.5,0.25,0.875,-0.125,0,0,0,0,0,0,0,0,0,0,0,',
    '#0 v1 seq=1 sys=42 comp=200 len=9 HEARTBEAT custom_mode=0 type=1 autopilot=12 base_mode=129 system_status=3 mavlink_version=3',
    '#76 v2 seq=2 sys=42 comp=200 len=32 COMMAND_LONG command=511 target_system=1 target_component=1 confirmation=0 params=115,5000,0,0,0,0,0, set_message_interval=115,5000',
    '#77 v2 seq=3 sys=42 comp=200 len=10 COMMAND_ACK command=511 result=4 progress=0 result_param2=-7 target_system=9 target_component=8',
    '#107 v2 seq=4 sys=42 comp=200 len=62 HIL_SENSOR time_usec=5000 zacc=-9.75 abs_pressure=1000.5 fields_updated=4095 id=0',
    '#253 v2 seq=5 sys=42 comp=200 len=13 STATUSTEXT severity=2 text=node says hi',
    `STATS bytes=${stream.length} frames=6 garbage=18 crc_errors=0 bad_length=0 unknown=0`,
  ];
  // garbage=18: exactly the three copies of the 6 garbage bytes. The false start bytes in them are
  // rejected for different reasons (flags, length, id) depending on what follows, so those counters
  // are not compared; that every real frame survives them is.
  if (lines.length !== want.length) fail(`our parser printed ${lines.length} lines, want ${want.length}:\n${out}`);
  lines.forEach((l, i) => {
    const w = want[i] || '';
    const norm = (s) => s.startsWith('STATS') ? s.replace(/ crc_errors=\d+ bad_length=\d+ unknown=\d+/, '') : s;
    if (norm(l) !== norm(w)) fail(`our decode of node frame ${i}:\n  got  ${l}\n  want ${w}`);
  });
  console.log(`our parser decoded ${lines.length - 1} frames encoded by node-mavlink`);
}

(async () => {
  fs.mkdirSync(workDir, { recursive: true });
  await weEncodeTheyDecode();
  theyEncodeWeDecode();
  if (failures > 0) {
    console.error(`check_mavlink: ${failures} failure(s)`);
    process.exit(1);
  }
  console.log('check_mavlink: all fields match');
})().catch((e) => {
  console.error('check_mavlink: ' + (e && e.stack ? e.stack : e));
  process.exit(1);
});
