#!/usr/bin/env node
// SPDX-License-Identifier: MIT
// A ground station written with node-mavlink (nobody here wrote its codec) runs QGroundControl's
// own sequence against the firmware in QEMU mps2-an500, on the same UART as the HIL link:
//   1. connect: wait for the vehicle's HEARTBEAT (system 1, component 1, MAV_AUTOPILOT_PX4,
//      MAV_TYPE_FIXED_WING), send ours (MAV_TYPE_GCS, 1 Hz of the flight's time);
//   2. PARAM_REQUEST_LIST; every index 0..param_count-1 must come (missing ones are read by index,
//      as QGC does), INT32 values bytewise;
//   3. PARAM_SET in range (echoed), out of range (answered with the unchanged value and a
//      STATUSTEXT), and the two the flight needs: NAV_DLL_ACT = 2 (return), COM_DL_LOSS_T = 5 s;
//   4. a landing mission (take-off, approach waypoint, NAV_LAND) is accepted, one whose approach
//      is above the landing slope refused (MAV_MISSION_INVALID, "adjust landing approach"); upload the Hilbert mission (`fwsim plan write`, as QGC uploads a
//      .plan: MISSION_COUNT, then each MISSION_ITEM_INT on request, ended by MISSION_ACK
//      accepted), download it and compare item by item; a bad item (NAV_LOITER_TURNS) is refused
//      with its MISSION_ACK code and the mission stays as it was;
//   5. a short HIL flight, lock-stepped: this script sends the states (level flight 50 m over
//      home, nose 10 deg right of north, moving 15 m/s north) and waits for each
//      HIL_ACTUATOR_CONTROLS. It watches SYS_STATUS, ATTITUDE, GLOBAL_POSITION_INT, VFR_HUD
//      (heading = the yaw, 10 deg, not the track) and the heartbeat's custom mode, stops its
//      heartbeats after 1 s: after COM_DL_LOSS_T the firmware must enter data-link loss and
//      return (AUTO/RTL); then the heartbeats resume and MAV_CMD_DO_SET_MODE AUTO/MISSION must
//      bring the mission back (AUTO/MISSION), then AUTO/LAND must be accepted and shown; every
//      COMMAND_ACK is addressed to this ground station (255/190);
//   6. MAV_CMD_PREFLIGHT_REBOOT_SHUTDOWN(2): the image exits 0.
// Nothing depends on the host's speed: the flight is lock-stepped (every state answered before
// the next), the ground-station exchanges are request/answer; real-time bounds are hang guards.
//   node gcs_session.cjs QEMU IMAGE FWSIM WORK_DIR
'use strict';
const net = require('node:net');
const fs = require('node:fs');
const path = require('node:path');
const { spawn, execFileSync } = require('node:child_process');

let mavlink;
try {
  mavlink = require('node-mavlink');
} catch (e) {
  console.error('gcs_session: node-mavlink is not installed; run toolchain/bootstrap (npm ci in tests/interop)');
  process.exit(1);
}
const { MavLinkPacketSplitter, MavLinkPacketParser, MavLinkProtocolV2, minimal, common } = mavlink;
const REGISTRY = { ...minimal.REGISTRY, ...common.REGISTRY };

const [qemuBin, image, fwsim, workDir] = process.argv.slice(2);
if (!qemuBin || !image || !fwsim || !workDir) {
  console.error('usage: gcs_session.cjs QEMU IMAGE FWSIM WORK_DIR');
  process.exit(2);
}
const HANG_MS = 120000;  // a stuck image, not a slow host
let failures = 0;
function fail(msg) {
  failures++;
  console.error('FAIL: ' + msg);
}
function check(cond, msg) {
  if (!cond) fail(msg);
  return cond;
}

// ---- the Hilbert mission as QGC would upload it ----
fs.mkdirSync(workDir, { recursive: true });
const planPath = path.join(workDir, 'hilbert.plan');
execFileSync(fwsim, ['plan', 'write', '-o', planPath], { stdio: 'inherit' });
const plan = JSON.parse(fs.readFileSync(planPath, 'utf8'));
const HOME = plan.mission.plannedHomePosition;  // [lat, lon, alt AMSL]
const items = plan.mission.items.map((it, seq) => {
  const p = it.params.map((v) => (v === null ? NaN : v));
  return {
    seq, command: it.command, frame: it.frame, autocontinue: it.autoContinue ? 1 : 0,
    param1: Math.fround(p[0]), param2: Math.fround(p[1]), param3: Math.fround(p[2]),
    param4: Math.fround(p[3]), x: Math.round(p[4] * 1e7), y: Math.round(p[5] * 1e7), z: Math.fround(p[6]),
  };
});
console.log(`gcs_session: ${items.length} mission items from ${planPath}`);

// ---- the link ----
const gcs = new MavLinkProtocolV2(255, 190);  // QGC's system and component
const sim = new MavLinkProtocolV2(1, 200);    // the HIL simulator, as PX4's Gazebo plugin
let seqGcs = 0;
let seqSim = 0;
let sock = null;
let qemu = null;
let consoleText = '';
const inbox = [];  // decoded frames not yet consumed
let waiter = null;
const seen = {};   // message name -> count (whole session)
let lastHeartbeat = null;
const texts = [];
const telemetry = { SYS_STATUS: 0, ATTITUDE: 0, GLOBAL_POSITION_INT: 0, VFR_HUD: 0 };
let lastPos = null;
let lastHud = null;
let lastAtt = null;
const acks = [];

function sendGcs(msg) {
  sock.write(gcs.serialize(msg, seqGcs++ & 0xff));
}
function sendSim(msg) {
  sock.write(sim.serialize(msg, seqSim++ & 0xff));
}
function make(name, fields) {
  const m = new (common[name] || minimal[name])();
  Object.assign(m, fields);
  return m;
}

function onPacket(p) {
  const clazz = REGISTRY[p.header.msgid];
  if (!clazz) return fail(`unknown msgid ${p.header.msgid}`);
  const m = p.protocol.data(p.payload, clazz);
  const name = clazz.MSG_NAME;
  seen[name] = (seen[name] || 0) + 1;
  if (name === 'HEARTBEAT') lastHeartbeat = { m, sys: p.header.sysid, comp: p.header.compid };
  if (name === 'STATUSTEXT') {
    texts.push(m.text);
    console.log(`  statustext: ${m.text}`);
  }
  if (name in telemetry) telemetry[name]++;
  if (name === 'GLOBAL_POSITION_INT') lastPos = m;
  if (name === 'VFR_HUD') lastHud = m;
  if (name === 'ATTITUDE') lastAtt = m;
  if (name === 'COMMAND_ACK') acks.push(m);
  if (waiter && waiter.pred(name, m)) {
    const w = waiter;
    waiter = null;
    clearTimeout(w.timer);
    w.resolve({ name, m });
  } else if (inbox.length < 10000) {
    inbox.push({ name, m });
  }
}

/// The next frame satisfying pred (frames already in the inbox count, oldest first).
function next(pred, what, ms = HANG_MS) {
  const i = inbox.findIndex((f) => pred(f.name, f.m));
  if (i >= 0) return Promise.resolve(inbox.splice(0, i + 1).pop());
  inbox.length = 0;
  return new Promise((resolve, reject) => {
    const timer = setTimeout(() => {
      waiter = null;
      reject(new Error(`no ${what} within ${ms} ms`));
    }, ms);
    waiter = { pred, resolve, timer };
  });
}
function nextOrNull(pred, ms) {
  return next(pred, '', ms).catch(() => null);
}

// ---- the HIL states (lock-step) ----
const YAW_DEG = 10;  // the nose 10 deg right of the track (north): heading is the yaw
const YAW_Q = [Math.cos((YAW_DEG / 2) * Math.PI / 180), 0, 0, Math.sin((YAW_DEG / 2) * Math.PI / 180)];
let simTimeUs = 0;
function statePeriod(k, moving) {
  const t = k * 4000;
  simTimeUs = t;
  const chans = Object.fromEntries(Array.from({ length: 18 }, (_, i) => [`chan${i + 1}Raw`,
    i === 2 || i === 7 ? 1000 : i < 8 ? 1500 : 0]));
  sendSim(make('RcChannels', Object.assign({ timeBootMs: Math.floor(t / 1000), chancount: 8, rssi: 255 }, chans)));
  // Level, 50 m over home after the first state, 15 m/s north, moving north at that speed.
  const north_m = moving ? 15 * (t / 1e6) : 0;
  const lat = Math.round(HOME[0] * 1e7 + (north_m / 6371000) * (180 / Math.PI) * 1e7);
  sendSim(make('HilStateQuaternion', {
    timeUsec: BigInt(t), attitudeQuaternion: YAW_Q, rollspeed: 0, pitchspeed: 0, yawspeed: 0,
    lat, lon: Math.round(HOME[1] * 1e7), alt: Math.round(HOME[2] * 1000) + (k > 1 ? 50000 : 0),
    vx: 1500, vy: 0, vz: 0, indAirspeed: 1500, trueAirspeed: 1500, xacc: 0, yacc: 0, zacc: -1000,
  }));
  return t;
}

async function main() {
  const server = net.createServer();
  await new Promise((r) => server.listen(0, '127.0.0.1', r));
  const port = server.address().port;
  qemu = spawn(qemuBin, ['-M', 'mps2-an500', '-cpu', 'cortex-m7', '-display', 'none', '-monitor', 'none',
    '-chardev', `socket,id=hil,host=127.0.0.1,port=${port},nodelay=on`, '-serial', 'chardev:hil',
    '-semihosting-config', 'enable=on,target=native', '-icount', 'shift=0,align=off,sleep=off',
    '-kernel', image], { stdio: ['ignore', 'pipe', 'pipe'] });
  
  qemu.stdout.on('data', (d) => { consoleText += d; });
  qemu.stderr.on('data', (d) => { consoleText += d; });
  const exited = new Promise((r) => qemu.on('exit', (code) => r(code)));
  const guard = setTimeout(() => { fail('hang guard: the session took over 600 s'); qemu.kill(); process.exit(1); }, 600000);
  sock = await new Promise((r) => server.once('connection', r));
  sock.setNoDelay(true);
  const splitter = new MavLinkPacketSplitter({}, { onCrcError: () => fail('CRC error in a frame from the firmware') });
  sock.pipe(splitter).pipe(new MavLinkPacketParser()).on('data', onPacket);

  // 1. connect
  const hb = await next((n) => n === 'HEARTBEAT', 'vehicle HEARTBEAT');
  check(lastHeartbeat.sys === 1 && lastHeartbeat.comp === 1, `heartbeat from ${lastHeartbeat.sys}/${lastHeartbeat.comp}`);
  check(hb.m.autopilot === 12 && hb.m.type === 1, `autopilot ${hb.m.autopilot}, type ${hb.m.type}`);
  check((hb.m.baseMode & 1) !== 0, 'CUSTOM_MODE_ENABLED in base_mode');
  const gcsHeartbeat = () => sendGcs(make('Heartbeat', { type: 6, autopilot: 8, baseMode: 0, customMode: 0,
    systemStatus: 4, mavlinkVersion: 3 }));
  gcsHeartbeat();

  const wall0 = Date.now();
  const lap = (what) => console.log(`gcs_session: ${what} (${((Date.now() - wall0) / 1000).toFixed(1)} s wall)`);
  // 2. the parameter list
  sendGcs(make('ParamRequestList', { targetSystem: 1, targetComponent: 1 }));
  const params = new Map();
  let count = null;
  for (;;) {
    const f = await nextOrNull((n) => n === 'PARAM_VALUE', 3000);
    if (!f) break;
    count = f.m.paramCount;
    params.set(f.m.paramIndex, f.m);
    if (params.size === count) break;
  }
  check(count !== null && count > 100, `param_count ${count}`);
  for (let i = 0; count !== null && i < count; ++i) {
    if (params.has(i)) continue;
    sendGcs(make('ParamRequestRead', { targetSystem: 1, targetComponent: 1, paramId: '', paramIndex: i }));
    const f = await next((n, m) => n === 'PARAM_VALUE' && m.paramIndex === i, `PARAM_VALUE ${i}`, 5000);
    params.set(i, f.m);
  }
  check(params.size === count, `${params.size} of ${count} parameters`);
  const byName = new Map([...params.values()].map((m) => [m.paramId, m]));
  const intOf = (m) => { const b = Buffer.alloc(4); b.writeFloatLE(m.paramValue); return b.readInt32LE(); };
  const floatBits = (i) => { const b = Buffer.alloc(4); b.writeInt32LE(i); return b.readFloatLE(); };
  check(byName.get('NAV_RCL_ACT') && byName.get('NAV_RCL_ACT').paramType === 6 && intOf(byName.get('NAV_RCL_ACT')) === 2,
    'NAV_RCL_ACT as INT32 2 (bytewise)');
  check(byName.get('FW_R_TC') && byName.get('FW_R_TC').paramType === 9, 'FW_R_TC as REAL32');
  lap(`${params.size} parameters listed`);

  // 3. set one, one out of range, and the failsafe the flight exercises
  const setParam = async (name, value, type) => {
    sendGcs(make('ParamSet', { targetSystem: 1, targetComponent: 1, paramId: name,
      paramValue: type === 6 ? floatBits(value) : value, paramType: type }));
    const f = await next((n, m) => n === 'PARAM_VALUE' && m.paramId === name, `PARAM_VALUE ${name}`, 5000);
    return type === 6 ? intOf(f.m) : f.m.paramValue;
  };
  check(Math.abs((await setParam('FW_R_TC', 0.45, 9)) - 0.45) < 1e-6, 'FW_R_TC set to 0.45');
  const before = texts.length;
  check(Math.abs((await setParam('FW_R_TC', 50, 9)) - 0.45) < 1e-6, 'FW_R_TC = 50 answered with the unchanged 0.45');
  await nextOrNull((n, m) => n === 'STATUSTEXT' && m.text.startsWith('FW_R_TC'), 2000);
  check(texts.slice(before).some((t) => t.startsWith('FW_R_TC: value out of range')), 'the rejection says why');
  check((await setParam('NAV_DLL_ACT', 2, 6)) === 2, 'NAV_DLL_ACT = 2');
  check((await setParam('COM_DL_LOSS_T', 5, 6)) === 5, 'COM_DL_LOSS_T = 5');

  // 4. the mission: upload, a rejected upload, download and compare
  const upload = async (list) => {
    inbox.length = 0;  // requests left over from an earlier transfer are not this one's
    sendGcs(make('MissionCount', { targetSystem: 1, targetComponent: 1, count: list.length, missionType: 0, opaqueId: 0 }));
    for (;;) {
      const f = await next((n) => n === 'MISSION_REQUEST_INT' || n === 'MISSION_REQUEST' || n === 'MISSION_ACK',
        'mission request or ack', 5000);
      if (f.name === 'MISSION_ACK') return f.m.type;
      const it = list[f.m.seq];
      if (!it) { fail(`request for item ${f.m.seq} of ${list.length}`); return null; }
      sendGcs(make('MissionItemInt', Object.assign({ targetSystem: 1, targetComponent: 1, current: 0, missionType: 0 }, it)));
    }
  };
  // A landing 500 m north of home, its approach waypoint over home: on the slope at 40 m
  // ((500 - 4.7) tan 5 deg = 43.3 m), above it at 60 m.
  const lat7 = Math.round(HOME[0] * 1e7);
  const lon7 = Math.round(HOME[1] * 1e7);
  const north7 = (m) => Math.round((m / 6371000) * (180 / Math.PI) * 1e7);
  const navItem = (seq, command, x, z) => ({ seq, command, frame: 6, autocontinue: 1, param1: 0, param2: 0,
    param3: 0, param4: NaN, x, y: lon7, z });
  const landing = (approachAlt) => [navItem(0, 22, lat7, 30), navItem(1, 16, lat7, approachAlt),
    navItem(2, 21, lat7 + north7(500), 0)];
  const textsBefore = texts.length;
  check((await upload(landing(40))) === 0, 'a NAV_LAND mission accepted');
  check((await upload(landing(60))) === 5, 'an approach above the landing slope refused with MAV_MISSION_INVALID');
  await nextOrNull((n, m) => n === 'STATUSTEXT' && m.text.startsWith('mission item'), 2000);
  check(texts.slice(textsBefore).includes('mission item 2: adjust landing approach'), 'the refusal names the item and the reason');
  lap('landing missions: one accepted, one refused');
  check((await upload(items)) === 0, 'Hilbert mission upload accepted');
  const bad = items.slice(0, 3).map((it) => Object.assign({}, it));
  bad[2].command = 18;  // NAV_LOITER_TURNS: PX4 v1.10 refuses it for fixed wings
  check((await upload(bad)) === 3, 'NAV_LOITER_TURNS refused with MAV_MISSION_UNSUPPORTED');
  sendGcs(make('MissionRequestList', { targetSystem: 1, targetComponent: 1, missionType: 0 }));
  const c = await next((n) => n === 'MISSION_COUNT', 'MISSION_COUNT', 5000);
  check(c.m.count === items.length, `download count ${c.m.count} (uploaded ${items.length}): the bad upload changed nothing`);
  let mismatches = 0;
  for (let s = 0; s < c.m.count; ++s) {
    sendGcs(make('MissionRequestInt', { targetSystem: 1, targetComponent: 1, seq: s, missionType: 0 }));
    const f = await next((n, m) => n === 'MISSION_ITEM_INT' && m.seq === s, `MISSION_ITEM_INT ${s}`, 5000);
    const want = items[s];
    for (const k of ['command', 'frame', 'x', 'y', 'z', 'param1', 'param2', 'param3', 'param4']) {
      const a = f.m[k];
      const b = want[k];
      if (!(a === b || (Number.isNaN(a) && Number.isNaN(b)))) {
        if (mismatches++ < 5) fail(`item ${s} ${k}: ${a} != ${b}`);
      }
    }
  }
  sendGcs(make('MissionAck', { targetSystem: 1, targetComponent: 1, type: 0, missionType: 0, opaqueId: 0 }));
  check(mismatches === 0, `${mismatches} differences in the download`);
  lap(`mission uploaded, downloaded, ${c.m.count} items equal`);

  // 5. the flight: 1 s of GCS heartbeats, then silence until the return, then back to Mission
  const STOP_HB_US = 1000000;
  const modeOf = () => (lastHeartbeat ? lastHeartbeat.m.customMode : 0);
  let k = 1;
  let returnAt = null;
  let missionAgainAt = null;
  let landAt = null;
  let modeCmdSent = false;
  const fly = async () => {
    const t = statePeriod(k++, true);
    await next((n, m) => n === 'HIL_ACTUATOR_CONTROLS' && BigInt(m.timeUsec) === BigInt(t), `actuators for t=${t}`);
    // QGC's 1 Hz heartbeat, here every 0.2 s until STOP_HB_US (the last at 0.8 s), then none
    // until the return is seen; then 1 Hz again.
    if (t < STOP_HB_US ? t % 200000 === 0 : returnAt !== null && t % 1000000 === 0) gcsHeartbeat();
    return t;
  };
  const t0 = Date.now();
  while (k < 2500) {  // 10 s
    const t = await fly();
    if (k % 500 === 0) console.log(`gcs_session: t=${t / 1e6} s of flight (${((Date.now() - t0) / 1000).toFixed(1)} s wall)`);
    if (returnAt === null && modeOf() === 0x05040000) {
      returnAt = t;
      console.log(`gcs_session: AUTO/RTL at t=${t / 1e6} s`);
      gcsHeartbeat();
    }
    if (returnAt !== null && !modeCmdSent && t >= returnAt + 500000) {
      modeCmdSent = true;
      sendGcs(make('CommandLong', { targetSystem: 1, targetComponent: 1, command: 176, confirmation: 0,
        _param1: 1, _param2: 4, _param3: 4, _param4: 0, _param5: 0, _param6: 0, _param7: 0 }));
    }
    if (modeCmdSent && missionAgainAt === null && modeOf() === 0x04040000) {
      missionAgainAt = t;
      console.log(`gcs_session: AUTO/MISSION again at t=${t / 1e6} s`);
      sendGcs(make('CommandLong', { targetSystem: 1, targetComponent: 1, command: 176, confirmation: 0,
        _param1: 1, _param2: 4, _param3: 6, _param4: 0, _param5: 0, _param6: 0, _param7: 0 }));
    }
    if (missionAgainAt !== null && landAt === null && modeOf() === 0x06040000) {
      landAt = t;
      console.log(`gcs_session: AUTO/LAND at t=${t / 1e6} s`);
      break;
    }
    if (missionAgainAt !== null && t >= missionAgainAt + 1500000) break;
  }
  check(returnAt !== null, 'data-link loss: the heartbeat never showed AUTO/RTL');
  // The last heartbeat after the state at 0.8 s (counted at the next, 0.804 s): lost once
  // COM_DL_LOSS_T (5 s) has passed, at the failsafe's next 50 Hz decision; the vehicle's
  // heartbeat (1 Hz) shows it within a second.
  const fsText = texts.map((t) => /^FS t_ms=(\d+) mission->return lost=0x02$/.exec(t)).find((m) => m);
  check(fsText, 'the failsafe STATUSTEXT "FS t_ms=... mission->return lost=0x02"');
  const fsMs = fsText ? Number(fsText[1]) : 0;
  check(fsMs > 5804 && fsMs <= 5828, `data-link loss at t_ms=${fsMs} (the last GCS heartbeat at 804 ms, COM_DL_LOSS_T 5 s)`);
  check(returnAt === null || (returnAt > fsMs * 1000 && returnAt <= fsMs * 1000 + 1004000), `AUTO/RTL in the heartbeat at ${returnAt} us`);
  check(missionAgainAt !== null, 'DO_SET_MODE AUTO/MISSION did not bring the mission back');
  check(landAt !== null, 'DO_SET_MODE AUTO/LAND: the heartbeat never showed AUTO/LAND');
  check(acks.length >= 2 && acks.every((a) => a.command === 176 && a.result === 0), `COMMAND_ACKs for the two DO_SET_MODEs, accepted: ${JSON.stringify(acks.map((a) => [a.command, a.result]))}`);
  check(acks.every((a) => a.targetSystem === 255 && a.targetComponent === 190), 'every COMMAND_ACK addressed to 255/190');
  check(texts.some((t) => t === 'mission: flying the uploaded mission'), 'the flight flies the uploaded mission');
  const secs = (k - 1) * 0.004;
  for (const [name, hz] of Object.entries({ SYS_STATUS: 1, ATTITUDE: 15, GLOBAL_POSITION_INT: 5, VFR_HUD: 4 })) {
    // Telemetry is on the flight's time; allow the first second before the flight (board clock).
    check(telemetry[name] >= Math.floor(hz * secs * 0.9), `${name}: ${telemetry[name]} in ${secs.toFixed(1)} s (${hz} Hz)`);
  }
  check(lastPos && Math.abs(lastPos.relativeAlt - 50000) <= 1, `GLOBAL_POSITION_INT relative_alt ${lastPos && lastPos.relativeAlt}`);
  check(lastHud && Math.abs(lastHud.airspeed - 15) < 1e-3 && lastHud.heading === YAW_DEG,
    `VFR_HUD airspeed 15 m/s, heading ${lastHud && lastHud.heading} (the yaw, ${YAW_DEG} deg; the track is 0)`);
  check(lastPos && lastPos.hdg === YAW_DEG * 100, `GLOBAL_POSITION_INT hdg ${lastPos && lastPos.hdg} (the yaw, cdeg)`);
  check(lastAtt && Math.abs(lastAtt.roll) < 1e-6 && Math.abs(lastAtt.pitch) < 1e-6, 'ATTITUDE level');
  console.log(`gcs_session: flew ${secs.toFixed(2)} s; telemetry ${JSON.stringify(telemetry)}`);

  // 6. shut down
  sendSim(make('CommandLong', { targetSystem: 1, targetComponent: 1, command: 246, confirmation: 0,
    _param1: 2, _param2: 0, _param3: 0, _param4: 0, _param5: 0, _param6: 0, _param7: 0 }));
  const code = await Promise.race([exited, new Promise((r) => setTimeout(() => r('timeout'), 30000))]);
  if (code === 'timeout') qemu.kill();
  check(code === 0, `the image exited ${code}`);
  clearTimeout(guard);
  sock.destroy();
  server.close();
  const tail = consoleText.split('\n').filter((l) => !l.startsWith('t_us=')).slice(-8).join('\n');
  console.log('---- firmware console (end)\n' + tail);
  if (failures) {
    console.error(`gcs_session: ${failures} failure(s)`);
    process.exit(1);
  }
  console.log('gcs_session: PASS');
}

main().catch((e) => {
  console.error('gcs_session: ' + (e && e.stack ? e.stack : e));
  if (qemu) qemu.kill();
  console.error('---- firmware console (end)\n' + consoleText.split('\n').slice(-15).join('\n'));
  process.exit(1);
});
