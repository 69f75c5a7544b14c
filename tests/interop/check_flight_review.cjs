#!/usr/bin/env node
// SPDX-License-Identifier: MIT
// Flight Review's first steps on our flight logs, with the independent reader @foxglove/ulog:
//   1. load only the topics Flight Review reads (helper.py load_ulog_file's filter) and find the
//      fields its pages plot, with PX4 v1.10's types;
//   2. add_roll_pitch_yaw (pyulog's PX4ULog): roll/pitch/yaw from vehicle_attitude.q and
//      roll_d/pitch_d/yaw_d from vehicle_attitude_setpoint.q_d, the step that failed before;
//   3. the flight modes: the changes of vehicle_status.nav_state, each a mode it names;
//   4. the map: vehicle_gps_position in its pre-ver_data_format units (1e-7 deg, mm) with a 3D
//      fix, vehicle_global_position and vehicle_local_position around its reference agreeing.
// Also what every ULog reader relies on: timestamps that never go back within a topic, none 0.
// Usage: node check_flight_review.cjs <.ulg file or a directory of them>...
'use strict';
const path = require('node:path');
const fs = require('node:fs');

let ULog, MessageType, FileReader;
try {
  ({ ULog, MessageType } = require('@foxglove/ulog'));
  ({ FileReader } = require('@foxglove/ulog/node'));
} catch (e) {
  console.error('check_flight_review: @foxglove/ulog is not installed; run toolchain/bootstrap (npm ci in tests/interop)');
  process.exit(1);
}

const args = process.argv.slice(2);
if (args.length === 0) {
  console.error('usage: check_flight_review.cjs <.ulg file or directory>...');
  process.exit(2);
}

let failures = 0;
function fail(msg) {
  failures++;
  console.error('FAIL: ' + msg);
}

// The fields Flight Review's plots and tables read from each topic we log, with their v1.10 types
// (configured_plots.py, plotted_tables.py, helper.py, leaflet.py).
const READS = {
  vehicle_attitude: { q: 'float[4]' },
  vehicle_attitude_setpoint: { q_d: 'float[4]', yaw_sp_move_rate: 'float', roll_body: 'float', pitch_body: 'float',
    yaw_body: 'float', q_d_valid: 'bool', thrust_body: 'float[3]' },
  vehicle_angular_velocity: { xyz: 'float[3]' },
  vehicle_rates_setpoint: { roll: 'float', pitch: 'float', yaw: 'float' },
  vehicle_local_position: { x: 'float', y: 'float', z: 'float', vx: 'float', vy: 'float', vz: 'float',
    ref_lat: 'double', ref_lon: 'double', ref_alt: 'float', xy_global: 'bool', z_global: 'bool' },
  vehicle_global_position: { lat: 'double', lon: 'double', alt: 'float', vel_n: 'float', vel_e: 'float' },
  vehicle_gps_position: { lat: 'int32_t', lon: 'int32_t', alt: 'int32_t', fix_type: 'uint8_t', eph: 'float',
    epv: 'float', vel_m_s: 'float', satellites_used: 'uint8_t' },
  vehicle_status: { nav_state: 'uint8_t', is_vtol: 'bool', vehicle_type: 'uint8_t' },
  actuator_outputs: { noutputs: 'uint32_t', output: 'float[16]' },
  airspeed: { indicated_airspeed_m_s: 'float', true_airspeed_m_s: 'float', air_temperature_celsius: 'float' },
  sensor_combined: { gyro_rad: 'float[3]', accelerometer_m_s2: 'float[3]' },
};
const INFO = ['sys_name', 'ver_hw', 'ver_sw', 'sys_uuid', 'time_ref_utc'];
// Flight Review's flight_modes_table (config_tables.py): the nav_state values it names and shades
// (0-21 as in PX4 v1.10's vehicle_status.msg).
const MODES = { 0: 'Manual', 1: 'Altitude', 2: 'Position', 3: 'Mission', 4: 'Loiter', 5: 'Return to Land',
  6: 'Position (Slow)', 8: 'Altitude Cruise', 10: 'Acro', 12: 'Descend', 13: 'Terminate', 14: 'Offboard',
  15: 'Stabilized', 17: 'Takeoff', 18: 'Land', 19: 'Follow Target', 20: 'Precision Land', 21: 'Orbit' };

// pyulog PX4ULog.add_roll_pitch_yaw, term by term.
function rollPitchYaw(q) {
  return {
    roll: Math.atan2(2 * (q[0] * q[1] + q[2] * q[3]), 1 - 2 * (q[1] * q[1] + q[2] * q[2])),
    pitch: Math.asin(Math.max(-1, Math.min(1, 2 * (q[0] * q[2] - q[3] * q[1])))),
    yaw: Math.atan2(2 * (q[0] * q[3] + q[1] * q[2]), 1 - 2 * (q[2] * q[2] + q[3] * q[3])),
  };
}
const wrap = (a) => Math.atan2(Math.sin(a), Math.cos(a));

// PX4's map projection (lib/geo), forward: lat/lon to north/east metres around a reference.
const R = 6371000;
function project(refLat, refLon, lat, lon) {
  const d = Math.PI / 180;
  const p0 = refLat * d, p = lat * d, dl = (lon - refLon) * d;
  const cosC = Math.max(-1, Math.min(1, Math.sin(p0) * Math.sin(p) + Math.cos(p0) * Math.cos(p) * Math.cos(dl)));
  const c = Math.acos(cosC);
  const k = c === 0 ? 1 : c / Math.sin(c);
  return [k * (Math.cos(p0) * Math.sin(p) - Math.sin(p0) * Math.cos(p) * Math.cos(dl)) * R,
    k * Math.cos(p) * Math.sin(dl) * R];
}

function typeOf(f) {
  return `${f.type}${f.arrayLength ? `[${f.arrayLength}]` : ''}`;
}

async function checkLog(file) {
  const name = path.basename(file);
  const reader = new FileReader(file);
  try {
    await checkUlog(name, new ULog(reader));
  } finally {
    await reader.close();
  }
}

async function checkUlog(name, ulog) {
  await ulog.open();
  const h = ulog.header;
  for (const key of INFO) if (!h.information.has(key)) fail(`${name}: no info message ${key}`);

  // 1. The topics and fields Flight Review reads.
  for (const [topic, fields] of Object.entries(READS)) {
    const def = h.definitions.get(topic);
    if (!def) { fail(`${name}: no format for ${topic}`); continue; }
    for (const [field, type] of Object.entries(fields)) {
      const f = def.fields.find((x) => x.name === field);
      if (!f) fail(`${name}: ${topic} has no field ${field}`);
      else if (typeOf(f) !== type) fail(`${name}: ${topic}.${field} is ${typeOf(f)}, PX4 v1.10 has ${type}`);
    }
  }
  const topicOf = new Map();
  for (const [id, sub] of ulog.subscriptions) topicOf.set(id, sub.multiId === 0 ? sub.name : `${sub.name}/${sub.multiId}`);
  const data = new Map();
  const lastT = new Map();
  let last = 0n;
  for await (const msg of ulog.readMessages()) {
    if (msg.type !== MessageType.Data) continue;
    const topic = topicOf.get(msg.msgId);
    const t = msg.value.timestamp;
    if (t === 0n) fail(`${name}: ${topic} sample stamped 0, which Flight Review takes for invalid`);
    if (lastT.has(topic) && t < lastT.get(topic)) fail(`${name}: ${topic} goes back in time at ${t} us`);
    lastT.set(topic, t);
    if (t > last) last = t;
    if (!READS[topic]) continue;
    if (!data.has(topic)) data.set(topic, []);
    data.get(topic).push(msg.value);
  }
  for (const topic of Object.keys(READS)) if (!data.has(topic)) fail(`${name}: no samples of ${topic}`);
  if (failures > 0) return;

  // 2. add_roll_pitch_yaw on q and q_d.
  for (const a of data.get('vehicle_attitude')) {
    const n = Math.hypot(...a.q);
    const e = rollPitchYaw(a.q);
    if (!(Math.abs(n - 1) < 1e-5) || ![e.roll, e.pitch, e.yaw].every(Number.isFinite)) {
      fail(`${name}: vehicle_attitude.q at ${a.timestamp} us is not a unit quaternion: ${a.q}`);
      break;
    }
  }
  let worst = 0;
  for (const sp of data.get('vehicle_attitude_setpoint')) {
    if (!sp.q_d_valid) { fail(`${name}: vehicle_attitude_setpoint.q_d_valid false at ${sp.timestamp} us`); break; }
    const e = rollPitchYaw(sp.q_d);
    worst = Math.max(worst, Math.abs(wrap(e.roll - sp.roll_body)), Math.abs(wrap(e.pitch - sp.pitch_body)),
      Math.abs(wrap(e.yaw - sp.yaw_body)));
  }
  if (!(worst < 1e-5)) fail(`${name}: roll_d/pitch_d/yaw_d from q_d differ from roll/pitch/yaw_body by ${worst} rad`);

  // 3. Flight modes.
  const modes = [];
  for (const s of data.get('vehicle_status')) {
    if (modes.length === 0 || modes[modes.length - 1][1] !== s.nav_state) modes.push([s.timestamp, s.nav_state]);
    if (s.is_vtol) fail(`${name}: vehicle_status.is_vtol set`);
  }
  for (const [t, m] of modes) if (!(m in MODES)) fail(`${name}: nav_state ${m} at ${t} us is not a mode Flight Review names`);

  // 4. The map and the altitude plot.
  const local = data.get('vehicle_local_position');
  const ref = local[0];
  if (!ref.xy_global || !ref.z_global) fail(`${name}: vehicle_local_position has no global reference`);
  const byTime = new Map(local.map((p) => [p.timestamp, p]));
  let worstGlobal = 0, worstAlt = 0, matched = 0;
  for (const g of data.get('vehicle_global_position')) {
    const p = byTime.get(g.timestamp);
    if (!p) continue;
    matched++;
    const [n, e] = project(p.ref_lat, p.ref_lon, g.lat, g.lon);
    worstGlobal = Math.max(worstGlobal, Math.hypot(n - p.x, e - p.y));
    worstAlt = Math.max(worstAlt, Math.abs(g.alt - (p.ref_alt - p.z)));
  }
  if (matched === 0) fail(`${name}: no vehicle_global_position sample at a vehicle_local_position time`);
  if (!(worstGlobal < 0.05)) fail(`${name}: global and local positions differ by ${worstGlobal} m`);
  if (!(worstAlt < 0.01)) fail(`${name}: global altitude and ref_alt - z differ by ${worstAlt} m`);
  const gps = data.get('vehicle_gps_position');
  let worstGps = 0;
  const localTimes = local.map((p) => p.timestamp);
  for (const g of gps) {
    if (g.fix_type <= 2) { fail(`${name}: GPS fix_type ${g.fix_type} at ${g.timestamp} us: no map`); break; }
    // The nearest local position sample (10 Hz) to the fix (5 Hz, 100 ms old).
    let i = localTimes.findIndex((t) => t >= g.timestamp);
    if (i < 0) i = local.length - 1;
    const p = local[i];
    const [n, e] = project(ref.ref_lat, ref.ref_lon, g.lat * 1e-7, g.lon * 1e-7);
    worstGps = Math.max(worstGps, Math.hypot(n - p.x, e - p.y));
  }
  // GPS noise (0.5 m per axis) and its 100 ms delay at cruise speed: a few metres.
  if (!(worstGps < 15)) fail(`${name}: GPS track is ${worstGps} m from the local position`);

  const out = data.get('actuator_outputs');
  for (const o of out) {
    const used = o.output.slice(0, o.noutputs);
    if (o.noutputs === 0 || o.noutputs > 16 || used.some((v) => !(v >= 800 && v <= 2200)) ||
        o.output.slice(o.noutputs).some((v) => v !== 0)) {
      fail(`${name}: actuator_outputs at ${o.timestamp} us is not PWM: ${o.noutputs} ${o.output}`);
      break;
    }
  }
  const modeNames = modes.map(([, m]) => MODES[m]).join(' -> ');
  console.log(`${name}: ${Object.keys(READS).length} topics Flight Review reads, ` +
    `${data.get('vehicle_attitude_setpoint').length} setpoints (q_d to Euler within ${worst.toExponential(1)} rad), ` +
    `modes ${modeNames}, ${gps.length} GPS fixes (within ${worstGps.toFixed(1)} m of the track)`);
}

(async () => {
  const files = [];
  for (const a of args) {
    if (fs.statSync(a).isDirectory()) {
      for (const f of fs.readdirSync(a).sort()) if (f.endsWith('.ulg')) files.push(path.join(a, f));
    } else {
      files.push(a);
    }
  }
  if (files.length === 0) fail(`no .ulg files in ${args.join(' ')}`);
  for (const f of files) await checkLog(f);
  if (failures > 0) {
    console.error(`check_flight_review: ${failures} failure(s)`);
    process.exit(1);
  }
  console.log(`check_flight_review: ${files.length} log(s) pass Flight Review's first steps`);
})().catch((e) => {
  console.error('check_flight_review: ' + (e && e.stack ? e.stack : e));
  process.exit(1);
});
