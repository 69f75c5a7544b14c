#!/usr/bin/env node
// SPDX-License-Identifier: MIT
// Independent check of our ULog writer with @foxglove/ulog (pinned in package-lock.json):
// interop_writer writes a flight log with every testbed topic and known values; the reader must find
// the header, info (PX4's keys), parameters, formats (PX4 v1.10's fields and types), subscriptions
// (with multi ids), every sample's timestamp and field values exactly, and the text message.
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
  'vehicle_attitude/0': () => ({ q: [0.5, 0.5, -0.5, 0.5] }),
  'vehicle_angular_velocity/0': (k) => ({ timestamp_sample: tOf(k) - 500n, xyz: [0.5 * k, -0.25 * k, 0.125] }),
  'vehicle_attitude_setpoint/0': (k) => ({ roll_body: 0.25, pitch_body: 0.0625 * k, yaw_body: -1.5, yaw_sp_move_rate: 0,
    q_d: [1, 0, 0, 0], thrust_body: [0.5, 0, 0], q_d_valid: k % 2 === 0, roll_reset_integral: k === 0,
    pitch_reset_integral: k === 0, yaw_reset_integral: k === 1 }),
  'vehicle_rates_setpoint/0': (k) => ({ roll: 0.25 * k, pitch: -0.5, yaw: 0.0625, thrust_body: [0.75, 0, 0] }),
  'vehicle_local_position/0': (k) => ({ ref_timestamp: 1000n, ref_lat: 42.359623, ref_lon: -71.089067, ref_alt: 50,
    x: 10 * k, y: -2 * k, z: -100, vx: 15, vy: -0.5, vz: 0.25, yaw: 1.5,
    xy_valid: true, z_valid: true, v_xy_valid: true, v_z_valid: true, xy_global: true, z_global: false }),
  'vehicle_global_position/0': (k) => ({ lat: 42.359623 + 1e-6 * k, lon: -71.089067, alt: 150, vel_n: 15, vel_e: -0.5,
    vel_d: 0.25, yaw: 1.5 }),
  'vehicle_gps_position/0': (k) => ({ lat: 423596230 + k, lon: -710890670, alt: 150000, s_variance_m_s: 0.125, eph: 0.5,
    epv: 0.75, vel_m_s: 15, vel_n_m_s: 15, vel_e_m_s: -0.5, vel_d_m_s: 0.25, cog_rad: -0.03125, fix_type: 3,
    vel_ned_valid: true, satellites_used: 10 }),
  'vehicle_status/0': (k) => ({ arming_state: 2, nav_state: k < 5 ? 3 : 5, failsafe: k >= 5, vehicle_type: 2,
    is_vtol: false, rc_signal_lost: false, data_link_lost: k >= 5 }),
  'airspeed/0': () => ({ indicated_airspeed_m_s: 14.5, true_airspeed_m_s: 15, air_temperature_celsius: 15, confidence: 1 }),
  'sensor_combined/0': (k) => ({ gyro_rad: [0.5 * k, 0, -0.25], gyro_integral_dt: 4000,
    accelerometer_timestamp_relative: -2, accelerometer_m_s2: [0.5, -0.25, -9.75], accelerometer_integral_dt: 4000 }),
  'actuator_outputs/0': (k) => ({ noutputs: 8,
    output: [1500 + 10 * k, 1500, 1250, 1000 + 100 * k, 1750, 1500, 1500, 1500, 0, 0, 0, 0, 0, 0, 0, 0] }),
  'actuator_normalised/0': (k) => ({ commanded: [0.125 * k, -0.125 * k, 0.25, 0.75, -0.5],
    applied: [0, -0.125 * k, 0.25, 0.75, -0.5] }),
  'rcac_status/0': (k) => ({ channel: 0, z: 0.5 * k, u: -0.25 * k, rho: [1, 2, 3, 0], trace_p: 100 - k, resets: k }),
  'rcac_status/1': (k) => ({ channel: 1, z: 0.5 * k + 1, u: -0.25 * k, rho: [1, 2, 3, 4], trace_p: 100 - k, resets: k }),
  'estimator_status/0': (k) => ({ states: Array.from({ length: 24 }, (_, i) => 0.25 * i + k),
    covariances: Array.from({ length: 24 }, (_, i) => 0.0625 * i),
    control_mode_flags: 1 | 2 | (1 << 17) | (k >= 5 ? 4 : 0), mag_test_ratio: 0.125 * k, vel_test_ratio: 0.5,
    pos_test_ratio: 0.25, hgt_test_ratio: 1.5, tas_test_ratio: 0.75, filter_fault_flags: k === 7 ? 1 << 15 : 0,
    innovation_check_flags: k, n_states: 24 }),
};
// failure_state is logged once per change (samples 0 and 5), not every sample.
const FAILURE_SAMPLES = [0, 5];
const FAILURE = (k) => ({ transitions: Math.floor(k / 5), state_index: Math.floor(k / 5), failed_mask: k >= 5 ? 1 : 0,
  failed_components: k >= 5 ? 1 : 0, held_value: [0, 0, 0, 0, 0] });
// geofence_result: the first check and each change (violated from sample 6), with a warning then.
const GEOFENCE_SAMPLES = [0, 6];
const GEOFENCE = (k) => ({ geofence_violated: k >= 6, geofence_action: 1, home_required: true });
// Each format as PX4 v1.10's logger writes it (fields sorted by type size, .msg order within a size).
const FORMATS = {
  vehicle_attitude: ['uint64_t timestamp', 'float[4] q'],
  vehicle_angular_velocity: ['uint64_t timestamp', 'uint64_t timestamp_sample', 'float[3] xyz'],
  vehicle_attitude_setpoint: ['uint64_t timestamp', 'float roll_body', 'float pitch_body', 'float yaw_body',
    'float yaw_sp_move_rate', 'float[4] q_d', 'float[3] thrust_body', 'bool q_d_valid', 'bool roll_reset_integral',
    'bool pitch_reset_integral', 'bool yaw_reset_integral'],
  vehicle_rates_setpoint: ['uint64_t timestamp', 'float roll', 'float pitch', 'float yaw', 'float[3] thrust_body'],
  vehicle_local_position: ['uint64_t timestamp', 'uint64_t ref_timestamp', 'double ref_lat', 'double ref_lon',
    'float x', 'float y', 'float z', 'float vx', 'float vy', 'float vz', 'float yaw', 'float ref_alt',
    'bool xy_valid', 'bool z_valid', 'bool v_xy_valid', 'bool v_z_valid', 'bool xy_global', 'bool z_global'],
  vehicle_global_position: ['uint64_t timestamp', 'double lat', 'double lon', 'float alt', 'float vel_n', 'float vel_e',
    'float vel_d', 'float yaw'],
  vehicle_gps_position: ['uint64_t timestamp', 'int32_t lat', 'int32_t lon', 'int32_t alt', 'float s_variance_m_s',
    'float eph', 'float epv', 'float vel_m_s', 'float vel_n_m_s', 'float vel_e_m_s', 'float vel_d_m_s', 'float cog_rad',
    'uint8_t fix_type', 'bool vel_ned_valid', 'uint8_t satellites_used'],
  vehicle_status: ['uint64_t timestamp', 'uint8_t arming_state', 'uint8_t nav_state', 'bool failsafe',
    'uint8_t vehicle_type', 'bool is_vtol', 'bool rc_signal_lost', 'bool data_link_lost'],
  airspeed: ['uint64_t timestamp', 'float indicated_airspeed_m_s', 'float true_airspeed_m_s', 'float air_temperature_celsius', 'float confidence'],
  sensor_combined: ['uint64_t timestamp', 'float[3] gyro_rad', 'uint32_t gyro_integral_dt',
    'int32_t accelerometer_timestamp_relative', 'float[3] accelerometer_m_s2', 'uint32_t accelerometer_integral_dt'],
  actuator_outputs: ['uint64_t timestamp', 'uint32_t noutputs', 'float[16] output'],
  actuator_normalised: ['uint64_t timestamp', 'float[5] commanded', 'float[5] applied'],
  failure_state: ['uint64_t timestamp', 'uint32_t transitions', 'float[5] held_value', 'uint8_t state_index', 'uint8_t failed_mask',
    'uint16_t failed_components'],
  rcac_status: ['uint64_t timestamp', 'float z', 'float u', 'float[4] rho', 'float trace_p', 'uint32_t resets', 'uint8_t channel'],
  // PX4 v1.10's estimator_status names and types, the fields the onboard estimator has.
  estimator_status: ['uint64_t timestamp', 'float[24] states', 'float[24] covariances', 'uint32_t control_mode_flags',
    'float mag_test_ratio', 'float vel_test_ratio', 'float pos_test_ratio', 'float hgt_test_ratio', 'float tas_test_ratio',
    'uint16_t filter_fault_flags', 'uint16_t innovation_check_flags', 'uint8_t n_states'],
  // PX4 v1.10's geofence_result.
  geofence_result: ['uint64_t timestamp', 'bool geofence_violated', 'uint8_t geofence_action', 'bool home_required'],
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
  expectEq('info sys_uuid', h.information.get('sys_uuid'), '0123456789abcdef');
  expectEq('info time_ref_utc', h.information.get('time_ref_utc'), -3600);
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
  expectEq('subscriptions', [...keyOf.values()].sort(), [...Object.keys(EXPECTED), 'failure_state/0', 'geofence_result/0'].sort());

  const seen = new Map(Object.keys(EXPECTED).map((k) => [k, 0]));
  const failureStates = [];
  const geofence = [];
  const logs = [];
  for await (const msg of ulog.readMessages()) {
    if (msg.type === MessageType.Log) { logs.push(msg); continue; }
    if (msg.type !== MessageType.Data) continue;
    const key = keyOf.get(msg.msgId);
    if (key === 'failure_state/0') { failureStates.push(msg.value); continue; }
    if (key === 'geofence_result/0') { geofence.push(msg.value); continue; }
    const want = EXPECTED[key];
    if (!want) { fail(`data for unexpected msg_id ${msg.msgId}`); continue; }
    const k = seen.get(key);
    seen.set(key, k + 1);
    expectEq(`${key}[${k}].timestamp`, msg.value.timestamp, tOf(k));
    for (const [field, v] of Object.entries(want(k))) expectEq(`${key}[${k}].${field}`, msg.value[field], v);
  }
  for (const [key, n] of seen) expectEq(`samples of ${key}`, n, SAMPLES);
  expectEq('samples of failure_state/0', failureStates.length, FAILURE_SAMPLES.length);
  failureStates.forEach((v, i) => {
    const k = FAILURE_SAMPLES[i];
    expectEq(`failure_state/0[${i}].timestamp`, v.timestamp, tOf(k));
    for (const [field, w] of Object.entries(FAILURE(k))) expectEq(`failure_state/0[${i}].${field}`, v[field], w);
  });
  expectEq('samples of geofence_result/0', geofence.length, GEOFENCE_SAMPLES.length);
  geofence.forEach((v, i) => {
    const k = GEOFENCE_SAMPLES[i];
    expectEq(`geofence_result/0[${i}].timestamp`, v.timestamp, tOf(k));
    for (const [field, w] of Object.entries(GEOFENCE(k))) expectEq(`geofence_result/0[${i}].${field}`, v[field], w);
  });
  expectEq('log message count', logs.length, 2);
  if (logs.length === 2) {
    expectEq('log level', logs[0].logLevel, '4'.charCodeAt(0));
    expectEq('log timestamp', logs[0].timestamp, tOf(5));
    expectEq('log text', logs[0].message, 'failure: AIL_L stuck at 0');
    expectEq('geofence log level (warning)', logs[1].logLevel, '4'.charCodeAt(0));
    expectEq('geofence log timestamp', logs[1].timestamp, tOf(6));
    expectEq('geofence log text', logs[1].message, 'Geofence violated (breach 1, GF_ACTION 1)');
  }
  expectEq('time range', ulog.timeRange(), [tOf(0), tOf(SAMPLES - 1)]);

  if (failures > 0) {
    console.error(`check_ulog: ${failures} failure(s)`);
    process.exit(1);
  }
  console.log(`check_ulog: @foxglove/ulog read ${SAMPLES * seen.size + failureStates.length + geofence.length} samples of ${seen.size + 2} topic instances, all values match`);
})().catch((e) => {
  console.error('check_ulog: ' + (e && e.stack ? e.stack : e));
  process.exit(1);
});
