// SPDX-License-Identifier: MIT
// Budget image (QEMU mps2-an500): replays a recorded SITL flight (fwsim budget record: the sensor
// samples of every tick) through a real fw::FlightApp, estimator included, with the instruction
// counter on, and prints per-task and per-law costs:
//   qemu-system-arm ... -kernel budget.elf -append "trace=/abs/path/trace.bin"
// Exit 0: every task within its budget (firmware/perf/task_budget.hpp); 1: a budget exceeded (the
// task is named); 2: bad trace or parameters; 3: the replay diverged: the batch copies of the
// failure system or the position bench's copies from the application (their timing would not be
// the application's), or a sensor check fired (the recording has none).
#include <algorithm>
#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <utility>

#include "firmware/app/app_config.hpp"
#include "firmware/app/flight_app.hpp"
#include "firmware/app/param_table.hpp"
#include "firmware/boards/common/app_main.hpp"
#include "firmware/boards/common/stack_watermark.hpp"
#include "firmware/boards/common/syscalls.hpp"
#include "firmware/boards/qemu-m7/mps2_board.hpp"
#include "firmware/budget/failure_bench.hpp"
#include "firmware/budget/law_bench.hpp"
#include "firmware/budget/position_bench.hpp"
#include "firmware/budget/semihost_file.hpp"
#include "firmware/hil/hil_params.hpp"
#include "firmware/perf/budget_trace.hpp"
#include "firmware/perf/perf_report.hpp"
#include "firmware/text/text_buffer.hpp"
#include "hal/mps2/an500_memory_map.hpp"
#include "shared/core/schedule.hpp"
#include "shared/mavlink/frame_encoder.hpp"
#include "shared/mavlink/hil_state_quaternion.hpp"
#include "shared/mavlink/parser.hpp"
#include "shared/params/param_store.hpp"

namespace {

constexpr int kExitOverBudget = 1;
constexpr int kExitBadInput = 2;
constexpr int kExitBenchDiverged = 3;

std::uint32_t read_instructions() {
  return fw::Mps2An500Board::kCostCounter.count();
}

int fail(fw::Mps2An500Board& board, std::string_view what, std::string_view why) {
  fw::TextBuffer<200> line;
  line << "budget: " << what << ": " << why << "\n";
  board.console().write(line.view());
  return kExitBadInput;
}

// HIL_STATE_QUATERNION as the HIL link would send this state (velocities cm/s, airspeeds cm/s).
fc::mavlink::HilStateQuaternion hil_state(const fc::VehicleState& s) {
  fc::mavlink::HilStateQuaternion m;
  m.time_usec = s.time_us;
  m.attitude_quaternion = {s.q_nb.w(), s.q_nb.x(), s.q_nb.y(), s.q_nb.z()};
  m.rollspeed = s.rates_b.x();
  m.pitchspeed = s.rates_b.y();
  m.yawspeed = s.rates_b.z();
  m.alt = static_cast<std::int32_t>(-s.pos_ned.z() * 1000.0F);
  m.vx = static_cast<std::int16_t>(s.vel_ned.x() * 100.0F);
  m.vy = static_cast<std::int16_t>(s.vel_ned.y() * 100.0F);
  m.vz = static_cast<std::int16_t>(s.vel_ned.z() * 100.0F);
  m.ind_airspeed = static_cast<std::uint16_t>(s.airspeed_ias * 100.0F);
  m.true_airspeed = static_cast<std::uint16_t>(s.airspeed_tas * 100.0F);
  return m;
}

// Static: the application and the bench are large and must not live on the 16 KiB stack.
std::array<fc::MissionItem, fw::trace::kMaxMission> g_mission{};

}  // namespace

int fw::app_main() {
  static Mps2An500Board board;
  auto& console = board.console();

  const std::string_view path = board.option("trace");
  if (path.empty())
    return fail(board, "option trace", "missing (-append \"trace=/path/to/trace.bin\")");
  std::array<char, 200> path_z{};
  if (path.size() >= path_z.size())
    return fail(board, "option trace", "path longer than 199 characters");
  for (std::size_t i = 0; i < path.size(); ++i) path_z[i] = path[i];
  static SemihostFile file;
  if (!file.open(path_z.data(), path.size())) return fail(board, path, "cannot open");

  std::array<std::uint8_t, trace::kHeaderBytes> hbuf{};
  trace::Header header;
  if (!file.read_exact(hbuf)) return fail(board, path, "shorter than the header");
  if (const trace::DecodeError e = trace::decode_header(hbuf, header);
      e != trace::DecodeError::None) {
    return fail(board, path, trace::to_string(e));
  }

  static fc::ParamStore params{kParamTable};
  for (std::uint16_t i = 0; i < header.param_count; ++i) {
    std::array<std::uint8_t, trace::kParamBytes> pbuf{};
    if (!file.read_exact(pbuf)) return fail(board, path, "truncated in the parameters");
    const trace::Param p = trace::decode_param(pbuf);
    if (params.set(p.name_view(), p.value) != fc::ParamError::None) {
      return fail(board, p.name_view(), "parameter rejected (unknown or out of range)");
    }
  }
  for (std::uint16_t i = 0; i < header.mission_count; ++i) {
    std::array<std::uint8_t, trace::kMissionBytes> mbuf{};
    if (!file.read_exact(mbuf)) return fail(board, path, "truncated in the mission");
    if (const trace::DecodeError e = trace::decode_mission_item(mbuf, g_mission[i]);
        e != trace::DecodeError::None) {
      return fail(board, path, trace::to_string(e));
    }
  }
  AppConfigResult cfg = load_app_config(params);
  if (!cfg.ok()) return fail(board, cfg.param, cfg.reason);
  // The trace is a SITL flight, whose estimator has the simulator's receivers' settings (no pitot
  // latency, the simulated GPS's, the simulated field's declination): HIL's, whose delays and
  // declination hil_flight_test checks equal to SITL's. EKF2's defaults here (a 100 ms pitot
  // delay) would fuse each airspeed sample against the state of 100 ms before it and, on the
  // catapult's stroke, learn a 7 m/s wind that trips the airspeed innovation check: a replay that
  // no longer flies the recording.
  cfg.config.estimator = fw::hil_estimator_config();

  static FlightApp app(cfg.config);
  static LawBench bench(cfg.config);
  if (!app.load_mission(std::span<const fc::MissionItem>(g_mission.data(), header.mission_count))
           .ok()) {
    return fail(board, path, "mission rejected by the flight application");
  }
  app.set_cost_reader(&read_instructions);

  static fc::mavlink::Parser parser;
  fc::mavlink::FrameEncoder encoder({1, 1});
  static FailureBench failure_bench(cfg.config.failure);
  static PositionBench position_bench;
  // The flight application's counters, plus the MAVLink parser's (the app does not parse).
  BoardPerf<FlightApp> board_perf{app};
  // The judged table: the failure chain and the injector from the batch bench, position control
  // per update from the position bench (both finer than the counter's step), the rest from the
  // application's own counters.
  struct {
    const BoardPerf<FlightApp>& board;
    const FailureBench& failure;
    const PositionBench& position;
    PerfCounter& parse_per_byte;
    const PerfCounter& perf(Task t) const {
      if (t == Task::FailureChain) return failure.decide();
      if (t == Task::Injector) return failure.inject();
      if (t == Task::Position) return position.per_update();
      if (t == Task::SensorInjector) return failure.sensor_inject();
      return board.perf(t);
    }
  } table{board_perf, failure_bench, position_bench, board_perf.parse_per_byte};
  std::uint32_t frames_parsed = 0;
  std::uint32_t failure_events = 0;
  std::uint32_t max_failed = 0;
  std::uint64_t last_us = 0;
  std::uint32_t records = 0;
  // A sample with every sensor fresh, for the joint profile after the replay.
  static SensorInput joint_sample{};
  // The tick's cost by its place in the position control's 20 ms period (which part, if any, of
  // the position update it carries), for where the worst tick is (not judged).
  static std::array<PerfCounter, fc::period_ticks(fc::Stage::PositionControl)> tick_by_phase{};
  for (; records < header.record_count; ++records) {
    std::array<std::uint8_t, trace::kRecordBytes> rbuf{};
    if (!file.read_exact(rbuf)) return fail(board, path, "truncated in the records");
    // Not const: the sensor tick attacks the samples in place (the drivers' buffer).
    trace::Record rec = trace::decode_record(rbuf);
    const std::uint32_t position_calls = app.perf(Task::Position).count();
    const std::uint32_t rejected_states = app.status().nonfinite_state_count;
    const std::uint64_t tick_index = app.status().tick;
    const std::uint64_t tick_sum = app.perf(Task::Tick).sum();
    if (rec.sensors.gps_fresh && rec.sensors.airspeed_valid) joint_sample = rec.sensors;
    // The sensor tick: the estimator first (Task::Estimator), then the controllers on its output.
    position_bench.before_tick(app);
    (void)app.tick(rec.now_us, rec.sensors, rec.rc);
    const FlightStatus& st = app.status();
    if (app.perf(Task::Tick).sum() != tick_sum) {
      tick_by_phase[tick_index % tick_by_phase.size()].add(
          static_cast<std::uint32_t>(app.perf(Task::Tick).sum() - tick_sum));
    }
    // What the controllers flew on this tick, for the law benches and the parser's frame.
    const fc::VehicleState state = estimated_state(app.estimator().output(), rec.sensors);
    position_bench.after_tick(app, state, rec.now_us);
    failure_bench.on_tick(rec.now_us,
                          std::span<const std::uint16_t>(
                              rec.rc.pulse_us.data(),
                              std::min<std::size_t>(rec.rc.channel_count, rec.rc.pulse_us.size())),
                          st, st.nonfinite_state_count == rejected_states, &read_instructions);
    if (st.failure_event) ++failure_events;
    max_failed = std::max<std::uint32_t>(
        max_failed, static_cast<std::uint32_t>(std::popcount(st.failure_mask)));
    const float dt_s = records == 0 ? 0.004F : static_cast<float>(rec.now_us - last_us) * 1e-6F;
    bench.on_tick(state, st, app.position_status(),
                  app.perf(Task::Position).count() != position_calls, dt_s, &read_instructions);
    last_us = rec.now_us;

    // The MAVLink parser on the frame that carried this state: cost per byte of the frame.
    std::array<std::uint8_t, fc::mavlink::kMaxFrameLength> frame{};
    const std::size_t n = encoder.encode(hil_state(state), frame);
    const std::uint32_t t0 = read_instructions();
    parser.push(std::span<const std::uint8_t>(frame.data(), n),
                [&](const fc::mavlink::Frame&) { ++frames_parsed; });
    const std::uint32_t cost = read_instructions() - t0;
    if (n != 0) table.parse_per_byte.add(cost / static_cast<std::uint32_t>(n));
  }
  file.close();
  // The joint profile: the sensor injection point and the joint chain's decision, which the
  // default (actuator-only) flight does not run, on a 10-minute run of the joint chain with the
  // switch on, after the last replayed tick.
  constexpr std::uint32_t kJointTicks = 150'000;
  if (!failure_bench.run_joint(cfg.config.sensor_failure, joint_sample, last_us + 4000U,
                               kJointTicks)) {
    return fail(board, "joint profile", "the joint chain's configuration was refused");
  }

  TextBuffer<200> line;
  line << "budget: replayed records=";
  line.dec(records) << " seed=";
  line.dec(header.seed) << " unit=instructions resolution=";
  line.dec(hal::mps2::an500::kNsPerTick) << " opt=" << FW_BUDGET_OPT << "\n";
  console.write(line.view());
  line.clear();
  line << "budget: failures events=";
  line.dec(failure_events) << " max_failed_at_once=";
  line.dec(max_failed) << " rcac_enabled=";
  line.dec(cfg.config.rcac.enabled ? 1U : 0U) << "\n";
  console.write(line.view());

  line.clear();
  line << "budget: mavlink frames=";
  line.dec(frames_parsed) << " parser_errors=";
  line.dec(parser.stats().crc_errors) << "\n";
  console.write(line.view());

  write_perf_table(table, [&](std::string_view s) { console.write(s); });
  // The application's own counters of the finer-timed tasks, for comparison (not judged).
  for (const Task t : {Task::FailureChain, Task::Injector, Task::Position}) {
    const PerfCounter& c = app.perf(t);
    line.clear();
    line << "coarse task=" << budget_of(t).name << " count=";
    line.dec(c.count()) << " mean=";
    line.dec(c.mean()) << " max=";
    line.dec(c.max()) << "\n";
    console.write(line.view());
  }
  // Position control per tick: its update is spread over three ticks (the judged position_control
  // line is the three together, per update); each part's own cost, for the tick's share (not
  // judged).
  for (const auto& [part, name] : {std::pair{PositionPart::Navigator, "navigator"},
                                   std::pair{PositionPart::Lateral, "lateral"},
                                   std::pair{PositionPart::Longitudinal, "longitudinal"}}) {
    const PerfCounter& c = app.position_part(part);
    line.clear();
    line << "part task=position_control part=" << name << " count=";
    line.dec(c.count()) << " mean=";
    line.dec(c.mean()) << " max=";
    line.dec(c.max()) << "\n";
    console.write(line.view());
  }
  for (std::size_t phase = 0; phase < tick_by_phase.size(); ++phase) {
    const PerfCounter& c = tick_by_phase[phase];
    line.clear();
    line << "phase task=tick phase=";
    line.dec(static_cast<std::uint32_t>(phase)) << " count=";
    line.dec(c.count()) << " mean=";
    line.dec(c.mean()) << " max=";
    line.dec(c.max()) << "\n";
    console.write(line.view());
  }
  {
    const PerfCounter& c = failure_bench.joint_decide();
    line.clear();
    line << "joint task=failure_chain count=";
    line.dec(c.count()) << " min=";
    line.dec(c.min()) << " mean=";
    line.dec(c.mean()) << " max=";
    line.dec(c.max()) << " budget=";
    line.dec(budget_of(Task::FailureChain).budget) << " sensor_onsets=";
    line.dec(failure_bench.joint_sensor_onsets()) << " max_sensors_at_once=";
    line.dec(failure_bench.joint_max_sensors()) << "\n";
    console.write(line.view());
    line.clear();
    line << "budget: fine timer fixed=";
    line.dec(failure_bench.fine_timer().fixed()) << " spread=";
    line.dec(failure_bench.fine_timer().fixed_spread()) << "\n";
    console.write(line.view());
  }
  line.clear();
  line << "budget: position bench updates=";
  line.dec(position_bench.per_update().count()) << " not_reproduced=";
  line.dec(position_bench.mismatches()) << " worst_at_us=";
  line.dec(position_bench.worst_at_us()) << "\n";
  console.write(line.view());
  line.clear();
  line << "budget: failure batch copies=";
  line.dec(FailureBench::kCopies) << " mismatches=";
  line.dec(failure_bench.mismatches()) << " worst_decide_at_us=";
  line.dec(failure_bench.worst_decide_us()) << " worst_inject_at_us=";
  line.dec(failure_bench.worst_inject_us()) << "\n";
  console.write(line.view());
  for (const LawReference& r : kLawReferences) {
    const PerfCounter& c = bench.perf(r.law);
    line.clear();
    line << "law name=" << r.name << " count=";
    line.dec(c.count()) << " mean=";
    line.dec(c.mean()) << " max=";
    line.dec(c.max()) << " overhead=";
    line.dec(bench.overhead().mean()) << " reference=";
    line.dec(r.px4_instructions) << "\n";
    console.write(line.view());
  }
  line.clear();
  line << "stack used=";
  line.dec(stack_used_bytes()) << " reserved=";
  line.dec(stack_reserved_bytes()) << " heap_requests=";
  line.dec(heap_requests()) << "\n";
  console.write(line.view());

  int code = 0;
  for (const TaskBudget& b : kTaskBudgets) {
    if (table.perf(b.task).max() > b.budget) {
      line.clear();
      line << "budget: OVER task=" << b.name << " max=";
      line.dec(table.perf(b.task).max()) << " budget=";
      line.dec(b.budget) << "\n";
      console.write(line.view());
      code = kExitOverBudget;
    }
  }
  if (failure_bench.joint_decide().max() > budget_of(Task::FailureChain).budget) {
    line.clear();
    line << "budget: OVER task=failure_chain (joint) max=";
    line.dec(failure_bench.joint_decide().max()) << " budget=";
    line.dec(budget_of(Task::FailureChain).budget) << "\n";
    console.write(line.view());
    code = kExitOverBudget;
  }
  if (const std::uint64_t at = app.status().sensor_faults.first_us(); at != 0U) {
    // The recorded flight has no sensor failure: a check that fires means the replay's estimator
    // no longer follows the recording's (the numbers above would be of another flight).
    line.clear();
    line << "budget: a sensor check fired in the replay at_us=";
    line.dec(at) << "\n";
    console.write(line.view());
    code = kExitBenchDiverged;
  }
  if (heap_requests() != 0U) {
    console.write("budget: heap used\n");
    code = kExitOverBudget;
  }
  if (position_bench.mismatches() != 0U ||
      position_bench.per_update().count() != app.perf(Task::Position).count()) {
    // Every update must have been timed on its own path, as the application counted them.
    console.write("budget: position bench diverged from the application\n");
    code = kExitBenchDiverged;
  }
  if (failure_bench.mismatches() != 0U) {
    console.write("budget: failure batch diverged from the application\n");
    code = kExitBenchDiverged;
  }
  console.write(code == 0 ? "budget: PASS\n" : "budget: FAIL\n");
  return code;
}
