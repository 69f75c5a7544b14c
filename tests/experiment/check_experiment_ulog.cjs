#!/usr/bin/env node
// SPDX-License-Identifier: MIT
// Reads every ULog an experiment wrote with the independent reader @foxglove/ulog and checks it
// against what the flight says elsewhere: the topics and instances we subscribe, parameters that
// make the controller (FW_RCAC_EN, FW_RCAC_*_ALF) and the failure sequence (FW_AF_SEED), position
// samples equal to the CSV track at the same timestamps, failure_state samples for every failure
// transition in the result (one per change, none repeated, the last at the flight's end as the
// CSV's last row), one text message per transition, none from a state to itself, geofence_result
// once per change with a warning at each breach, and each
// topic's sample count over the flight at its logging interval (PX4 v1.10's logger default
// profile for PX4's topics, the design's ULog rate for the testbed's own).
// Usage: node check_experiment_ulog.cjs <experiment output dir>
'use strict';
const path = require('node:path');
const fs = require('node:fs');

const interop = path.join(__dirname, '..', 'interop', 'node_modules');
let ULog, MessageType, FileReader;
try {
  ({ ULog, MessageType } = require(path.join(interop, '@foxglove/ulog')));
  ({ FileReader } = require(path.join(interop, '@foxglove/ulog/node')));
} catch (e) {
  console.error('check_experiment_ulog: @foxglove/ulog is not installed; run toolchain/bootstrap (npm ci in tests/interop)');
  process.exit(1);
}

const dir = process.argv[2];
if (!dir) {
  console.error('usage: check_experiment_ulog.cjs <experiment output dir>');
  process.exit(2);
}
let failures = 0;
const fail = (m) => { failures++; console.error('FAIL: ' + m); };

const TOPICS = ['vehicle_attitude/0', 'vehicle_angular_velocity/0', 'vehicle_attitude_setpoint/0',
  'vehicle_rates_setpoint/0', 'vehicle_local_position/0', 'vehicle_global_position/0', 'vehicle_gps_position/0',
  'vehicle_status/0', 'airspeed/0', 'sensor_combined/0', 'actuator_outputs/0', 'actuator_normalised/0',
  'failure_state/0', 'estimator_status/0', 'geofence_result/0', 'rcac_status/0', 'rcac_status/1', 'rcac_status/2', 'rcac_status/3', 'rcac_status/4'];

// PX4 v1.10 logger, default profile: interval in ms per topic (0: every sample, the GPS's 5 Hz).
const PX4_INTERVAL_MS = {
  'vehicle_attitude/0': 50, 'vehicle_angular_velocity/0': 20, 'vehicle_attitude_setpoint/0': 100,
  'vehicle_rates_setpoint/0': 20, 'vehicle_local_position/0': 100, 'vehicle_global_position/0': 200,
  'vehicle_status/0': 200, 'airspeed/0': 200, 'sensor_combined/0': 100, 'actuator_outputs/0': 100,
  'estimator_status/0': 200,
};
const GPS_HZ = 5;

function readCsv(file) {
  const lines = fs.readFileSync(file, 'utf8').trim().split('\n').slice(1);
  return lines.map((l) => l.split(',').map(Number));
}

(async () => {
  const design = JSON.parse(fs.readFileSync(path.join(dir, 'experiment.json'), 'utf8'));
  if (!design || !(design.ulog_rate_hz > 0)) fail(`${dir}/experiment.json: no ulog_rate_hz`);
  const flights = path.join(dir, 'flights');
  const logs = fs.readdirSync(flights).filter((f) => f.endsWith('.ulg')).sort();
  if (logs.length === 0) fail(`no .ulg files in ${flights}`);
  let samples = 0;
  for (const name of logs) {
    const id = name.slice(0, -4);
    const result = JSON.parse(fs.readFileSync(path.join(flights, id + '.json'), 'utf8'));
    const track = readCsv(path.join(flights, id + '.csv'));
    const ulog = new ULog(new FileReader(path.join(flights, name)));
    await ulog.open();
    const h = ulog.header;
    const param = (p) => (h.parameters.get(p) ? h.parameters.get(p).value : undefined);
    const rcac = result.controller !== 'pid';
    if (param('FW_RCAC_EN') !== (rcac ? 1 : 0)) fail(`${id}: FW_RCAC_EN = ${param('FW_RCAC_EN')}`);
    if (rcac) {
      const alpha = Number(result.controller.slice(4));
      for (const ch of ['PTCH', 'ROLL', 'PR', 'RR', 'YR']) {
        const v = param(`FW_RCAC_${ch}_ALF`);
        if (Math.abs(v - alpha) > 1e-6) fail(`${id}: FW_RCAC_${ch}_ALF = ${v}, want ${alpha}`);
      }
    }
    if (param('FW_AF_SEED') !== result.failure_seed) fail(`${id}: FW_AF_SEED = ${param('FW_AF_SEED')}, want ${result.failure_seed}`);
    if (h.information.get('sys_name') !== 'fwfail') fail(`${id}: sys_name ${h.information.get('sys_name')}`);
    for (const key of ['ver_sw', 'sys_uuid', 'time_ref_utc']) if (!h.information.has(key)) fail(`${id}: no info ${key}`);

    const keyOf = new Map();
    for (const [mid, sub] of ulog.subscriptions) keyOf.set(mid, `${sub.name}/${sub.multiId}`);
    const subs = [...keyOf.values()].sort();
    for (const t of TOPICS) if (!subs.includes(t)) fail(`${id}: no subscription ${t}`);

    const count = new Map();
    const pos = new Map();  // timestamp (us) -> [x, y, z]
    const failureStates = [];
    const geofence = [];
    const texts = [];
    const normalised = [];
    const pwm = [];
    for await (const msg of ulog.readMessages()) {
      if (msg.type === MessageType.Log) { texts.push(msg); continue; }
      if (msg.type !== MessageType.Data) continue;
      const key = keyOf.get(msg.msgId);
      count.set(key, (count.get(key) || 0) + 1);
      samples++;
      const v = msg.value;
      if (key === 'vehicle_local_position/0') pos.set(v.timestamp, [v.x, v.y, v.z]);
      if (key === 'failure_state/0') failureStates.push(v);
      if (key === 'geofence_result/0') geofence.push(v);
      if (key === 'actuator_normalised/0') normalised.push(v);
      if (key === 'actuator_outputs/0') pwm.push(v);
    }
    // The chain runs from the failure switch-on: a clean flight (or one that ends before the
    // switch) has no failure_state sample at all.
    const cond = (design.conditions || []).find((c) => c.name === result.condition);
    const chainRan = !!(cond && cond.failure) && result.duration_s > design.failure_on_s;
    for (const t of TOPICS) {
      if (t === 'failure_state/0' && !chainRan) {
        if (count.get(t) > 0) fail(`${id}: ${count.get(t)} failure_state samples, but the chain never ran`);
      } else if (!(count.get(t) > 0)) fail(`${id}: no samples of ${t}`);
    }
    // geofence_result: the first check, then one sample per change; each breach is a warning text
    // at its time (GF_ACTION 1, PX4 v1.10's default, which the designs keep).
    for (let i = 1; i < geofence.length; i++) {
      if (geofence[i].geofence_violated === geofence[i - 1].geofence_violated)
        fail(`${id}: geofence_result at ${geofence[i].timestamp} us repeats the previous sample`);
    }
    for (const g of geofence.filter((s) => s.geofence_violated)) {
      if (!texts.some((m) => m.timestamp === g.timestamp && m.message.startsWith('Geofence violated') &&
        m.logLevel === '4'.charCodeAt(0)))
        fail(`${id}: no 'Geofence violated' warning at the breach at ${g.timestamp} us`);
    }
    // Each topic at its interval: one sample per multiple of it after time 0 (time 0 is never
    // logged); vehicle_status also at each failsafe change.
    const expected = { ...Object.fromEntries(Object.entries(PX4_INTERVAL_MS).map(([t, ms]) => [t, result.duration_s * 1e3 / ms])),
      'vehicle_gps_position/0': result.duration_s * GPS_HZ, 'actuator_normalised/0': result.duration_s * design.ulog_rate_hz };
    for (let c = 0; c < 5; c++) expected[`rcac_status/${c}`] = result.duration_s * design.ulog_rate_hz;
    const failsafeTexts = texts.filter((m) => m.message.startsWith('failsafe:')).length;
    for (const [t, want] of Object.entries(expected)) {
      const got = count.get(t) || 0;
      const extra = t === 'vehicle_status/0' ? failsafeTexts : 0;
      if (got < Math.floor(want) - 1 || got > Math.floor(want) + 1 + extra) {
        fail(`${id}: ${got} samples of ${t} over ${result.duration_s} s, want ${Math.floor(want)}`);
      }
    }
    // Track rows (2 Hz) fall on vehicle_local_position's sample times (10 Hz): same position to
    // the CSV's mm.
    let matched = 0;
    for (const [t, n, e, alt] of track) {
      const p = pos.get(BigInt(Math.round(t * 1e6)));
      if (!p) continue;
      matched++;
      if (Math.abs(p[0] - n) > 2e-3 + 1e-6 * Math.abs(n) || Math.abs(p[1] - e) > 2e-3 + 1e-6 * Math.abs(e) ||
          Math.abs(-p[2] - alt) > 2e-3 + 1e-6 * Math.abs(alt)) {
        fail(`${id}: position at ${t} s: ulog ${p}, csv ${n},${e},${alt}`);
        break;
      }
    }
    if (matched < track.length - 2) fail(`${id}: only ${matched} of ${track.length} track rows found in the ULog`);
    // Every transition of the result is a failure_state sample with its time and mask, and a text.
    for (const ev of result.timeline) {
      const t = BigInt(Math.round(ev[0] * 1e6));
      if (!failureStates.some((f) => f.timestamp === t && f.failed_mask === ev[2] && f.state_index === ev[1])) {
        fail(`${id}: no failure_state sample for the transition at ${ev[0]} s to state ${ev[1]}`);
      }
    }
    // One failure_state sample per change: never the same state twice in a row.
    const sameState = (a, b) => a.transitions === b.transitions && a.state_index === b.state_index &&
      a.failed_mask === b.failed_mask && a.held_value.every((x, i) => x === b.held_value[i]);
    for (let i = 1; i < failureStates.length - 1; i++) {
      if (sameState(failureStates[i - 1], failureStates[i])) {
        fail(`${id}: failure_state at ${failureStates[i].timestamp} us repeats the previous sample`);
        break;
      }
    }
    // ... and the last one at the flight's end, with the CSV's last row (and its mask).
    const lastRow = track[track.length - 1];
    const lastState = failureStates[failureStates.length - 1];
    // The first at the switch-on, in ground.
    const onUs = BigInt(Math.round(design.failure_on_s * 1e6));
    if (chainRan && (!failureStates[0] || failureStates[0].timestamp < onUs || failureStates[0].failed_mask !== 0)) {
      fail(`${id}: first failure_state ${failureStates[0] && failureStates[0].timestamp} us is not the switch-on at ${onUs} us in ground`);
    }
    if (chainRan && (!lastState || lastState.timestamp !== BigInt(Math.round(lastRow[0] * 1e6)) || lastState.failed_mask !== lastRow[4])) {
      fail(`${id}: last failure_state ${lastState && lastState.timestamp} us mask ${lastState && lastState.failed_mask}, ` +
        `CSV ends at ${lastRow[0]} s with mask ${lastRow[4]}`);
    }
    const transitionTexts = texts.filter((m) => m.message.startsWith('failure: state'));
    for (const m of transitionTexts) {
      const ft = /^failure: state (\d+) -> (\d+)/.exec(m.message);
      if (ft && ft[1] === ft[2]) fail(`${id}: "${m.message}": a transition from a state to itself`);
    }
    if (transitionTexts.length !== result.timeline.length) {
      fail(`${id}: ${transitionTexts.length} transition messages, result has ${result.timeline.length}`);
    }
    if (result.condition === 'clean' && failureStates.some((f) => f.failed_mask !== 0)) fail(`${id}: clean flight with a failure`);
    if (normalised.some((a) => a.commanded.length !== 5 || a.applied.length !== 5)) fail(`${id}: actuator_normalised not 5 wide`);
    if (pwm.some((a) => a.noutputs !== 8 || a.output.length !== 16)) fail(`${id}: actuator_outputs not 8 of 16 PWM outputs`);
  }
  if (failures > 0) {
    console.error(`check_experiment_ulog: ${failures} failure(s)`);
    process.exit(1);
  }
  console.log(`check_experiment_ulog: @foxglove/ulog read ${logs.length} flight logs (${samples} samples); topics, parameters, positions and failure events match`);
})().catch((e) => {
  console.error('check_experiment_ulog: ' + (e && e.stack ? e.stack : e));
  process.exit(1);
});
