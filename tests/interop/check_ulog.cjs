#!/usr/bin/env node
// SPDX-License-Identifier: MIT
// Independent check of our ULog writer with @foxglove/ulog (pinned in package-lock.json):
// interop_writer writes a flight log with every testbed topic and known values; the reader must find
// the header, info, parameters, formats, subscriptions (with multi ids), every sample's timestamp and
// field values exactly, and the text message.
// Usage: node check_ulog.cjs <interop_writer> <work dir>
'use strict';
const path = require('node:path');
const fs = require('node:fs');
const { execFileSync } = require('node:child_process');

let ULog, MessageType, FileReader;
try {
  ({ ULog, MessageType } = require('@foxglove/ulog'));
  ({ FileReader } = require('@foxglove/ulog/node'));
} catch (e) {
  console.error('check_ulog: @foxglove/ulog is not installed; run toolchain/bootstrap (npm ci in tests/interop)');
  process.exit(1);
}

const [writer, workDir] = process.argv.slice(2);
if (!writer || !workDir) {
  console.error('usage: check_ulog.cjs <interop_writer> <work dir>');
  process.exit(2);
}

let failures = 0;
function fail(msg) {
  failures++;
  console.error('FAIL: ' + msg);
}
function same(a, b) {
  if (Array.isArray(b)) return Array.isArray(a) && a.length === b.length && b.every((x, i) => a[i] === x);
  return a === b;
}
function expectEq(what, got, want) {
  if (!same(got, want)) fail(`${what}: got ${JSON.stringify(got, (_, v) => typeof v === 'bigint' ? `${v}n` : v)}, want ${JSON.stringify(want, (_, v) => typeof v === 'bigint' ? `${v}n` : v)}`);
}

// What interop_writer.cpp (write_ulog) logs for sample k, restated by hand. Every value is exact in float.
const SAMPLES = 10;
const tOf = (k) => BigInt(1000 + 4000 * k);
const EXPECTED = {
  'vehicle_attitude/0': (k) => ({ rollspeed: 0.5 * k, pitchspeed: -0.25 * k, yawspeed: 0.125, q: [1, 0, 0, 0] }),
  'vehicle_attitude_setpoint/0': (k) => ({ roll_body: 0.25, pitch_body: 0.0625 * k, yaw_body: -1.5, thrust_body: [0.5, 0, 0] }),
  'vehicle_local_position/0': (k) => ({ x: 10 * k, y: -2 * k, z: -100, vx: 15, vy: -0.5, vz: 0.25 }),
  'actuator_outputs/0': (k) => ({ noutputs: 5, output: [0.125 * k, -0.125 * k, 0.25, 0.75, -0.5] }),
  'actuator_outputs/1': (k) => ({ noutputs: 5, output: [0, -0.125 * k, 0.25, 0.75, -0.5] }),
  'failure_state/0': (k) => ({ transitions: Math.floor(k / 5), state_index: Math.floor(k / 5), failed_mask: k >= 5 ? 1 : 0,
    held_value: [0, 0, 0, 0, 0] }),
  'rcac_status/0': (k) => ({ channel: 0, z: 0.5 * k, u: -0.25 * k, rho: [1, 2, 3, 0], trace_p: 100 - k, resets: k }),
  'rcac_status/1': (k) => ({ channel: 1, z: 0.5 * k + 1, u: -0.25 * k, rho: [1, 2, 3, 4], trace_p: 100 - k, resets: k }),
  'airspeed/0': () => ({ indicated_airspeed_m_s: 14.5, true_airspeed_m_s: 15, air_temperature_celsius: 15, confidence: 1 }),
};
const FORMATS = {
  vehicle_attitude: ['uint64_t timestamp', 'float rollspeed', 'float pitchspeed', 'float yawspeed', 'float[4] q'],
  vehicle_attitude_setpoint: ['uint64_t timestamp', 'float roll_body', 'float pitch_body', 'float yaw_body', 'float[3] thrust_body'],
  vehicle_local_position: ['uint64_t timestamp', 'float x', 'float y', 'float z', 'float vx', 'float vy', 'float vz'],
  actuator_outputs: ['uint64_t timestamp', 'uint32_t noutputs', 'float[5] output'],
  failure_state: ['uint64_t timestamp', 'uint32_t transitions', 'float[5] held_value', 'uint8_t state_index', 'uint8_t failed_mask'],
  rcac_status: ['uint64_t timestamp', 'float z', 'float u', 'float[4] rho', 'float trace_p', 'uint32_t resets', 'uint8_t channel'],
  airspeed: ['uint64_t timestamp', 'float indicated_airspeed_m_s', 'float true_airspeed_m_s', 'float air_temperature_celsius', 'float confidence'],
};

(async () => {
  fs.mkdirSync(workDir, { recursive: true });
  const file = path.join(workDir, 'interop_sample.ulg');
  execFileSync(writer, ['ulog-write', file], { stdio: 'inherit' });

  const ulog = new ULog(new FileReader(file));
  await ulog.open();
  const h = ulog.header;
  expectEq('version', h.version, 1);
  expectEq('start timestamp', h.timestamp, 1000n);
  expectEq('flag bits', h.flagBits && [...h.flagBits.compatibleFlags, ...h.flagBits.incompatibleFlags], new Array(16).fill(0));
  expectEq('info sys_name', h.information.get('sys_name'), 'fwfail');
  expectEq('info ver_hw', h.information.get('ver_hw'), 'SITL');
  expectEq('info ver_sw', h.information.get('ver_sw'), 'interop');
  expectEq('parameter FW_RR_P', h.parameters.get('FW_RR_P') && h.parameters.get('FW_RR_P').value, 0.125);
  expectEq('parameter FW_ARSP_MODE', h.parameters.get('FW_ARSP_MODE') && h.parameters.get('FW_ARSP_MODE').value, 1);
  expectEq('parameter count', h.parameters.size, 2);

  expectEq('format count', h.definitions.size, Object.keys(FORMATS).length);
  for (const [name, fields] of Object.entries(FORMATS)) {
    const def = h.definitions.get(name);
    if (!def) { fail(`no format for ${name}`); continue; }
    expectEq(`format ${name}`, def.fields.map((f) => `${f.type}${f.arrayLength ? `[${f.arrayLength}]` : ''} ${f.name}`), fields);
  }

  const keyOf = new Map();
  for (const [id, sub] of ulog.subscriptions) keyOf.set(id, `${sub.name}/${sub.multiId}`);
  expectEq('subscriptions', [...keyOf.values()].sort(), Object.keys(EXPECTED).sort());

  const seen = new Map(Object.keys(EXPECTED).map((k) => [k, 0]));
  const logs = [];
  for await (const msg of ulog.readMessages()) {
    if (msg.type === MessageType.Log) { logs.push(msg); continue; }
    if (msg.type !== MessageType.Data) continue;
    const key = keyOf.get(msg.msgId);
    const want = EXPECTED[key];
    if (!want) { fail(`data for unexpected msg_id ${msg.msgId}`); continue; }
    const k = seen.get(key);
    seen.set(key, k + 1);
    expectEq(`${key}[${k}].timestamp`, msg.value.timestamp, tOf(k));
    for (const [field, v] of Object.entries(want(k))) expectEq(`${key}[${k}].${field}`, msg.value[field], v);
  }
  for (const [key, n] of seen) expectEq(`samples of ${key}`, n, SAMPLES);
  expectEq('log message count', logs.length, 1);
  if (logs.length === 1) {
    expectEq('log level', logs[0].logLevel, '4'.charCodeAt(0));
    expectEq('log timestamp', logs[0].timestamp, tOf(5));
    expectEq('log text', logs[0].message, 'failure: AIL_L stuck at 0');
  }
  expectEq('time range', ulog.timeRange(), [tOf(0), tOf(SAMPLES - 1)]);

  if (failures > 0) {
    console.error(`check_ulog: ${failures} failure(s)`);
    process.exit(1);
  }
  console.log(`check_ulog: @foxglove/ulog read ${SAMPLES * seen.size} samples of ${seen.size} topic instances, all values match`);
})().catch((e) => {
  console.error('check_ulog: ' + (e && e.stack ? e.stack : e));
  process.exit(1);
});
