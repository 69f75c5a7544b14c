#!/usr/bin/env node
// SPDX-License-Identifier: MIT
// HIL interop: node-mavlink (an independent decoder) decodes every frame the simulator's
// HIL endpoint and the firmware's HIL link sent in one flight (raw captures of both directions),
// and the fields carry what we meant, restated here from the protocol and the scenario:
//   sim -> firmware: per 4 ms step, with one time stamp, in sensor mode (`fwsim hil` default,
//     PX4's HIL set) HIL_GPS at the receiver's 5 Hz fixes (3-D, 10 satellites, eph/epv of its noise
//     model), RC_CHANNELS, HIL_SENSOR closing the step (fields_updated: the IMU every step, baro
//     and pitot every 20 ms, magnetometer every 50 ms, the simulated sensors' rates); in state
//     mode (--hil-input state) RC_CHANNELS, HIL_STATE_QUATERNION closing the step (first state at
//     home), no sensor set; the mode is the stream's (its first step); the failure switch on RC
//     channel 8 inside the window, a final COMMAND_LONG shutdown;
//   firmware -> sim: one HIL_ACTUATOR_CONTROLS per state with its time stamp (armed; in sensor
//     mode disarmed with zero controls until the estimator's check passes), controls in range in
//     the AIL_L, AIL_R, ELE, THR, RUD layout, HEARTBEAT once per simulated second, STATUSTEXT for
//     failure-chain steps inside the window, NAMED_VALUE_FLOAT status, the shutdown ack, and the
//     perf counters every 10 s of sim time: NAMED_VALUE_FLOAT <task>_max and <task>_avg per task
//     (names taken from the first batch: the task list belongs to the firmware), integers in
//     counter units, every worst case positive (the estimator's: in sensor mode only) and never
//     falling, each mean at most its worst.
// Usage: node check_hil_mavlink.cjs <sent_by_sim.bin> <sent_by_firmware.bin> <switch_on_s> <switch_off_s>
'use strict';
const fs = require('node:fs');
const { Readable } = require('node:stream');

let mavlink;
try {
  mavlink = require('node-mavlink');
} catch (e) {
  console.error('check_hil_mavlink: node-mavlink is not installed (NODE_PATH=tests/interop/node_modules; toolchain/bootstrap)');
  process.exit(1);
}
const { MavLinkPacketSplitter, MavLinkPacketParser, minimal, common } = mavlink;
const REGISTRY = { ...minimal.REGISTRY, ...common.REGISTRY };

const [simFile, fwFile, onArg, offArg] = process.argv.slice(2);
if (!simFile || !fwFile || onArg === undefined || offArg === undefined) {
  console.error('usage: check_hil_mavlink.cjs <sent_by_sim.bin> <sent_by_firmware.bin> <switch_on_s> <switch_off_s>');
  process.exit(2);
}
const ON_US = BigInt(Math.round(Number(onArg) * 1e6));
const OFF_US = BigInt(Math.round(Number(offArg) * 1e6));
const HOME_LAT = 473977418;  // HilEndpointConfig's default home, degE7
const HOME_LON = 85455939;
const STEP_US = 4000n;
const PERF_PERIOD_MS = 10000;
const PERF_NAME = /^([a-z0-9]{1,6})_(max|avg)$/;

let failures = 0;
const seen = new Set();
function fail(msg) {
  failures++;
  if (!seen.has(msg.split(':')[0])) console.error('FAIL: ' + msg);  // first of each kind only
  seen.add(msg.split(':')[0]);
}

function decodeAll(buffer, who) {
  return new Promise((resolve, reject) => {
    const splitter = new MavLinkPacketSplitter({}, { onCrcError: () => fail(`${who}: node-mavlink reports a CRC error`) });
    const out = [];
    Readable.from([buffer]).pipe(splitter).pipe(new MavLinkPacketParser())
      .on('data', (p) => {
        const clazz = REGISTRY[p.header.msgid];
        if (!clazz) return fail(`${who}: unknown msgid ${p.header.msgid}`);
        out.push({ name: clazz.MSG_NAME, header: p.header, len: p.buffer.length, m: p.protocol.data(p.payload, clazz) });
      })
      .on('end', () => {
        if (splitter._invalidPackagesCount !== 0) fail(`${who}: ${splitter._invalidPackagesCount} invalid packets`);
        if (splitter._unknownPackagesCount !== 0) fail(`${who}: ${splitter._unknownPackagesCount} unknown packets`);
        const covered = out.reduce((n, p) => n + p.len, 0);
        if (covered !== buffer.length) fail(`${who}: packets cover ${covered} of ${buffer.length} bytes`);
        resolve(out);
      })
      .on('error', reject);
  });
}

function checkSequence(who, packets) {
  packets.forEach((p, i) => {
    if (p.header.magic !== 0xfd) fail(`${who} v2: packet ${i} is not MAVLink v2`);
    if (p.header.seq !== i % 256) fail(`${who} seq: packet ${i} has seq ${p.header.seq}`);
  });
}

// The simulated sensors' sample periods (sim::SensorSuite), us, and the fields_updated bits.
const IMU_BITS = 0x3f;
const MAG_BITS = 0x1c0;
const BARO_BITS = 0x200 | 0x800 | 0x1000;  // abs_pressure, pressure_alt, temperature
const PITOT_BITS = 0x400;
const GPS_EPH_CM = 71;  // sqrt(2) * 0.5 m horizontal sigma
const GPS_EPV_CM = 75;  // 1.5 * 0.5 m

function checkSim(packets) {
  checkSequence('sim', packets);
  const first = packets.find((p) => p.name === 'HIL_SENSOR' || p.name === 'HIL_STATE_QUATERNION');
  const sensorMode = first !== undefined && first.name === 'HIL_SENSOR';
  const allowed = new Set(sensorMode ? ['HIL_SENSOR', 'HIL_GPS', 'RC_CHANNELS', 'COMMAND_LONG']
                                     : ['RC_CHANNELS', 'HIL_STATE_QUATERNION', 'COMMAND_LONG']);
  let stepTime = null;  // the last closed step's
  let states = 0;
  let gpsFixes = 0;
  let switchOnSeen = false;
  const nextStep = () => (stepTime === null ? 0n : stepTime + STEP_US);
  for (const { name, m, header } of packets) {
    if (!allowed.has(name)) fail(`sim set: unexpected ${name} (${sensorMode ? 'sensor' : 'state'} mode)`);
    if (header.sysid !== 1 || header.compid !== 200) fail(`sim address: ${header.sysid}/${header.compid}, want 1/200`);
    if (name === 'HIL_SENSOR') {
      const t = m.timeUsec;
      if (t !== nextStep()) fail(`sim HIL_SENSOR time: ${t}, want ${nextStep()}`);
      // A sensor samples in the first step at or after each multiple of its period.
      const sampled = (period) => t === 0n || t / period !== (t - STEP_US) / period;
      const want = IMU_BITS | (sampled(50000n) ? MAG_BITS : 0) | (sampled(20000n) ? BARO_BITS | PITOT_BITS : 0);
      if (m.fieldsUpdated !== want) fail(`sim HIL_SENSOR fields_updated: ${m.fieldsUpdated} at ${t} us, want ${want}`);
      if (t === 0n && Math.abs(m.zacc + 9.80665) > 0.5) fail(`sim HIL_SENSOR at rest: zacc ${m.zacc}, want about -9.81`);
      if (!(m.absPressure > 900 && m.absPressure < 1100)) fail(`sim HIL_SENSOR abs_pressure: ${m.absPressure} hPa`);
      if (!(Math.hypot(m.xmag, m.ymag, m.zmag) > 0.3 && Math.hypot(m.xmag, m.ymag, m.zmag) < 0.7)) fail(`sim HIL_SENSOR mag: ${m.xmag} ${m.ymag} ${m.zmag} G`);
      stepTime = t;
      states++;
    } else if (name === 'HIL_GPS') {
      const t = m.timeUsec;
      if (t !== nextStep()) fail(`sim HIL_GPS time: ${t}, want the step's ${nextStep()}`);
      if (t % 200000n !== 0n || BigInt(gpsFixes) * 200000n !== t) fail(`sim HIL_GPS rate: fix ${gpsFixes} at ${t}, want every 200 ms`);
      if (m.fixType !== 3 || m.satellitesVisible !== 10 || m.eph !== GPS_EPH_CM || m.epv !== GPS_EPV_CM) fail('sim HIL_GPS fix fields');
      if (gpsFixes === 0 && (Math.abs(m.lat - HOME_LAT) > 450 || Math.abs(m.lon - HOME_LON) > 700)) fail(`sim first fix: at ${m.lat}, ${m.lon}, want within 5 m of home`);
      if (Math.abs(m.lat - HOME_LAT) > 200000 || Math.abs(m.lon - HOME_LON) > 200000) fail('sim fix: more than 2 km from home');
      if (Math.abs(Math.hypot(m.vn, m.ve) - m.vel) > 2) fail(`sim HIL_GPS vel: ${m.vel} cm/s for vn ${m.vn} ve ${m.ve}`);
      gpsFixes++;
    } else if (name === 'RC_CHANNELS') {
      const t = BigInt(m.timeBootMs) * 1000n;
      if (t !== nextStep()) fail(`sim RC_CHANNELS time: ${t} us, want ${nextStep()}`);
      const on = t >= ON_US && t < OFF_US;
      switchOnSeen ||= on;
      if (m.chancount !== 8) fail(`sim RC_CHANNELS chancount: ${m.chancount}`);
      if (m.chan8Raw !== (on ? 2000 : 1000)) fail(`sim RC_CHANNELS ch8: ${m.chan8Raw} at ${t} us, want ${on ? 2000 : 1000}`);
      if (m.chan1Raw !== 1500 || m.chan3Raw !== 1000) fail(`sim RC_CHANNELS sticks: ch1 ${m.chan1Raw} ch3 ${m.chan3Raw}`);
      if (m.chan9Raw !== 65535 || m.chan18Raw !== 65535) fail('sim RC_CHANNELS unused channels: want 65535');
    } else if (name === 'HIL_STATE_QUATERNION') {
      if (m.timeUsec !== nextStep()) fail(`sim HIL_STATE_QUATERNION time: ${m.timeUsec}, want ${nextStep()}`);
      const q = m.attitudeQuaternion;
      const n2 = q.reduce((s, x) => s + x * x, 0);
      if (Math.abs(n2 - 1) > 1e-5) fail(`sim HIL_STATE_QUATERNION quaternion norm^2 ${n2}`);
      if (states === 0) {
        if (m.lat !== HOME_LAT || m.lon !== HOME_LON) fail(`sim first state: at ${m.lat}, ${m.lon}, want home`);
        if (m.indAirspeed !== 0 || m.vx !== 0) fail('sim first state: not at rest');
      }
      if (Math.abs(m.lat - HOME_LAT) > 200000 || Math.abs(m.lon - HOME_LON) > 200000) fail('sim state: more than 2 km from home');
      stepTime = m.timeUsec;
      states++;
    } else if (name === 'COMMAND_LONG') {
      if (m.command !== 246 || m._param1 !== 2 || m.targetSystem !== 1) fail(`sim COMMAND_LONG: ${JSON.stringify(m, (k, v) => typeof v === 'bigint' ? String(v) : v)}`);
    }
  }
  const last = packets[packets.length - 1];
  if (!last || last.name !== 'COMMAND_LONG') fail('sim end: the last frame is not the shutdown command');
  if (ON_US < (stepTime ?? 0n) && !switchOnSeen) fail('sim switch: never on');
  if (sensorMode && gpsFixes === 0) fail('sim HIL_GPS: none in sensor mode');
  return { states, lastTime: stepTime, sensorMode };
}

function checkFirmware(packets, sim) {
  checkSequence('firmware', packets);
  let actuators = 0;
  let heartbeats = 0;
  let expectTime = 0n;
  let failMask = null;
  let lastMisIdx = -1;
  let texts = 0;
  let ackOk = false;
  let armedSeen = false;
  const perfBatches = new Map();  // time_boot_ms -> Map(name -> value)
  for (const { name, m, header } of packets) {
    if (header.sysid !== 1 || header.compid !== 1) fail(`firmware address: ${header.sysid}/${header.compid}`);
    if (name === 'HIL_ACTUATOR_CONTROLS') {
      if (m.timeUsec !== expectTime) fail(`firmware HIL_ACTUATOR_CONTROLS time: ${m.timeUsec}, want ${expectTime}`);
      expectTime = m.timeUsec + STEP_US;
      // Sensor mode: disarmed (mode 0, outputs at rest) until the estimator's preflight check has
      // passed on the ground, within the first second; armed from then on.
      const mayWait = sim.sensorMode && !armedSeen && m.timeUsec < 1000000n;
      if (m.flags !== 1n || (m.mode !== 128 && !(mayWait && m.mode === 0))) fail(`firmware HIL_ACTUATOR_CONTROLS flags/mode: ${m.flags}/${m.mode} at ${m.timeUsec}`);
      armedSeen ||= m.mode === 128;
      if (m.mode === 0 && m.controls.some((x) => x !== 0)) fail('firmware disarmed controls: not 0');
      const c = m.controls;
      for (const i of [0, 1, 2, 4]) if (!(c[i] >= -1 && c[i] <= 1)) fail(`firmware controls[${i}] = ${c[i]}`);
      if (!(c[3] >= 0 && c[3] <= 1)) fail(`firmware throttle controls[3] = ${c[3]}`);
      if (c.slice(5).some((x) => x !== 0)) fail('firmware controls[5..15]: not 0');
      actuators++;
    } else if (name === 'HEARTBEAT') {
      if (m.type !== 1 || (m.baseMode & 32) === 0 || m.mavlinkVersion !== 3) fail(`firmware HEARTBEAT: type ${m.type} base_mode ${m.baseMode}`);
      // Lock-stepped (armed) heartbeats follow sim time; disarmed ones, sent while no state arrives
      // (before the first and after the last), follow the board's own clock and are not counted.
      if ((m.baseMode & 128) !== 0) heartbeats++;
    } else if (name === 'STATUSTEXT') {
      // A HIL state loss on the board's clock (no state for FW_FS_STATE_T: the simulator paused
      // or ended) is logged but, like the disarmed heartbeats, not part of the lock-stepped flight.
      if (/^FS board_ms=\d+ HIL state (lost, outputs safe|back)$/.test(m.text)) {
        if (m.severity !== 2 && m.severity !== 6) fail(`firmware STATUSTEXT severity ${m.severity}`);
        continue;
      }
      const r = /^FAIL t_ms=(\d+) (\d+)->(\d+) mask=0x([0-9a-f]{2})$/.exec(m.text);
      if (!r) { fail(`firmware STATUSTEXT text: '${m.text}'`); continue; }
      const t = BigInt(r[1]) * 1000n;
      if (m.severity !== 4) fail(`firmware STATUSTEXT severity ${m.severity}`);
      if (t < ON_US || t >= OFF_US || (t - ON_US) % 1000000n !== 0n) fail(`firmware STATUSTEXT time: ${t} us outside the 1 s steps of the window`);
      failMask = parseInt(r[4], 16);
      texts++;
    } else if (name === 'NAMED_VALUE_FLOAT') {
      if (m.name === 'MIS_IDX') {
        if (!Number.isInteger(m.value) || m.value < lastMisIdx) fail(`firmware MIS_IDX ${m.value} after ${lastMisIdx}`);
        lastMisIdx = m.value;
      } else if (m.name === 'FAIL_MASK') {
        if (failMask !== null && m.value !== failMask) fail(`firmware FAIL_MASK ${m.value}, last STATUSTEXT said ${failMask}`);
      } else if (PERF_NAME.test(m.name)) {
        if (!perfBatches.has(m.timeBootMs)) perfBatches.set(m.timeBootMs, new Map());
        const batch = perfBatches.get(m.timeBootMs);
        if (batch.has(m.name)) fail(`firmware perf: ${m.name} twice at ${m.timeBootMs} ms`);
        batch.set(m.name, m.value);
      } else if (m.name !== 'MIS_DONE' && m.name !== 'FAIL_ST') {
        fail(`firmware NAMED_VALUE_FLOAT name '${m.name}'`);
      }
    } else if (name === 'COMMAND_ACK') {
      ackOk = m.command === 246 && m.result === 0;
    } else {
      fail(`firmware set: unexpected ${name}`);
    }
  }
  if (actuators !== sim.states) fail(`firmware replies: ${actuators} HIL_ACTUATOR_CONTROLS for ${sim.states} states`);
  const wantHeartbeats = Number(sim.lastTime / 1000000n) + 1;
  // One per second of sim time; the first second's may go out disarmed, before the first state.
  if (heartbeats < wantHeartbeats - 1 || heartbeats > wantHeartbeats) {
    fail(`firmware armed HEARTBEAT count: ${heartbeats}, want ${wantHeartbeats - 1}..${wantHeartbeats} (1 Hz of sim time)`);
  }
  if (!ackOk) fail('firmware end: no COMMAND_ACK accepting the shutdown');
  if (lastMisIdx < 1) fail('firmware MIS_IDX: the mission never advanced');
  const perf = checkPerf(perfBatches, sim);
  return { actuators, heartbeats, texts, perf };
}

// The perf batches: one per 10 s of sim time (the first state is at 0), the same names in each,
// a _max and an _avg per task.
function checkPerf(batches, sim) {
  const want = Math.floor(Number(sim.lastTime ?? 0n) / 1000 / PERF_PERIOD_MS);
  if (batches.size !== want) fail(`firmware perf batches: ${batches.size}, want ${want} (every 10 s of sim time)`);
  let names = null;
  let k = 0;
  const lastMax = new Map();
  for (const [t, batch] of batches) {
    k++;
    if (t !== k * PERF_PERIOD_MS) fail(`firmware perf time: batch ${k} at ${t} ms, want ${k * PERF_PERIOD_MS}`);
    const these = [...batch.keys()].sort().join(',');
    if (names === null) names = these;
    if (these !== names) fail(`firmware perf names: ${these} at ${t} ms, first batch had ${names}`);
    for (const [name, value] of batch) {
      const [, task, stat] = PERF_NAME.exec(name);
      if (!Number.isInteger(value) || value < 0) fail(`firmware perf value: ${name} = ${value}, want a non-negative integer`);
      if (stat === 'max') {
        if (!batch.has(`${task}_avg`)) fail(`firmware perf: ${name} without ${task}_avg at ${t} ms`);
        // The estimator runs on sensor input only: a state-fed HIL flight reports it idle (0).
        const idle = task === 'ekf' && !sim.sensorMode;
        if (idle ? value !== 0 : !(value > 0)) {
          fail(`firmware perf worst case: ${name} = ${value} at ${t} ms, want ${idle ? '0 (state-fed HIL)' : '> 0'}`);
        }
        if (value < (lastMax.get(task) ?? 0)) fail(`firmware perf worst case: ${name} fell to ${value} at ${t} ms`);
        lastMax.set(task, value);
      } else {
        if (!batch.has(`${task}_max`)) fail(`firmware perf: ${name} without ${task}_max at ${t} ms`);
        else if (value > batch.get(`${task}_max`)) fail(`firmware perf mean: ${name} = ${value} above ${task}_max at ${t} ms`);
      }
    }
  }
  return { batches: batches.size, tasks: names === null ? 0 : names.split(',').length / 2, lastMax };
}

(async () => {
  const sim = await decodeAll(fs.readFileSync(simFile), 'sim');
  const fw = await decodeAll(fs.readFileSync(fwFile), 'firmware');
  const s = checkSim(sim);
  const f = checkFirmware(fw, s);
  console.log(`node-mavlink decoded ${sim.length} frames from the simulator (${s.states} steps, ` +
              `${s.sensorMode ? 'sensor' : 'state'} mode) and ` +
              `${fw.length} from the firmware (${f.actuators} actuator replies, ${f.heartbeats} heartbeats, ` +
              `${f.texts} failure texts, ${f.perf.batches} perf batches of ${f.perf.tasks} tasks)`);
  if (f.perf.lastMax.size > 0) {
    console.log('firmware perf worst cases: ' + [...f.perf.lastMax].map(([k, v]) => `${k}=${v}`).join(' '));
  }
  if (failures > 0) {
    console.error(`check_hil_mavlink: ${failures} failures`);
    process.exit(1);
  }
  console.log('check_hil_mavlink: PASS');
})().catch((e) => {
  console.error(e);
  process.exit(1);
});
