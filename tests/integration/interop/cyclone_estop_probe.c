// SPDX-License-Identifier: Apache-2.0
// A Cyclone DDS participant that joins a running simulated lab (Fast DDS) on the same domain and
// uses only the QoS idl/README.md documents for a foreign endpoint ("Interoperability: what a
// foreign endpoint must request and offer"): it reads RobotState and WheelCommand (and Health),
// waits until every robot drives, engages the emergency stop, checks that every agent commands
// zero and every robot's estimated velocity falls to ~0 within bounds and stays there, then
// releases the stop and checks that the robots drive again (so the lab run can complete).
//
// The types come from the project's IDL through Cyclone's idlc; only the DDS type name of each
// topic descriptor is replaced by the ROS 2 name the Fast DDS side registers
// (hrvo_msgs::msg::dds_::<T>_): with idlc's own name (hrvo_msgs::msg::<T>) nothing matches.
//
// --estop-writer volatile / --command-reader shared deliberately break the contract (the two
// mistakes of issue 19), --state-reader transient-local adds a RobotState reader that asks for
// more durability than the localization offers. With --expect refused the probe checks that the
// lab refuses them as documented: a volatile stop matches no reader, the bridge names topic and
// policy on its Health and the robots keep driving; the transient-local reader gets nothing and
// the localization names topic and policy on its Health.
//
// Exit status: 0 every check passed, 1 a check failed (one line says which), 2 bad arguments.

#define _POSIX_C_SOURCE 200809L  // clock_gettime, strdup

#include <dds/dds.h>
#include <math.h>
#include <stdarg.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "EmergencyStop.h"
#include "Health.h"
#include "RobotState.h"
#include "WheelCommand.h"

enum { kMaxRobots = 32, kMaxTake = 64 };

/// Wheel speed [m/s] at or below which a command counts as a stop (agents send exact zeros).
static const double kStoppedWheelSpeed = 1e-3;
/// Speed [m/s] above which a robot counts as driving (wheels or estimate).
static const double kDrivingSpeed = 0.05;
/// Estimated speed [m/s] at or below which a robot counts as standing.
static const double kStandingSpeed = 0.02;
/// Distance [m] a standing robot's estimate may wander during the hold (estimation noise is
/// ~0.3 mm at p95 in the lab).
static const double kMaxStandingDrift = 0.01;

typedef struct {
  int id;
  // Before the stop.
  bool commanded_to_drive;  // a WheelCommand with a wheel faster than kDrivingSpeed
  bool seen_driving;        // a RobotState faster than kDrivingSpeed
  double speed_at_engage;   // [m/s] last estimated speed before the stop
  // After the stop (seconds after the engage write; < 0: not yet).
  double command_zero_after;  // first all-zero WheelCommand
  double standing_after;      // first RobotState at or below kStandingSpeed
  double standing_x, standing_y;
  double max_drift;  // [m] from where it stood, during the hold
  long commands_while_engaged;
  long nonzero_after_zero;  // commands that drove again while the stop was engaged
  double max_wheel_after_zero;
  // After the release.
  double driving_again_after;
  // Refused stop (--expect refused): commands that still drove this long after the engage.
  long driving_after_window;
  double last_speed;  // [m/s] latest estimate
} Robot;

typedef enum { kPhaseWaitDriving, kPhaseEngaged, kPhaseReleased } Phase;

typedef struct {
  // Arguments.
  int domain;
  int robot_count;
  int expected_estop_readers;
  bool estop_volatile;
  bool command_shared;
  bool state_transient_local;
  bool expect_refused;
  double startup_timeout;
  double stop_within;
  double stand_within;
  double hold;
  double resume_within;
  double engage_speed;
  // DDS.
  dds_entity_t participant, waitset;
  dds_entity_t state_reader, command_reader, health_reader, estop_writer;
  dds_entity_t transient_state_reader;  // --state-reader transient-local; 0 otherwise
  // State.
  Robot robots[kMaxRobots];
  Phase phase;
  double engage_time, release_time;  // monotonic [s]
  long states_read, commands_read, health_read;
  long wakes, timeouts;               // waitset returns: triggered, timed out
  double first_state, first_command;  // monotonic [s]; 0: none yet
  uint32_t incompatible_seen[5];      // per endpoint: last total_count reported
  long transient_states_read;
  bool contract_broken;  // one of our documented endpoints was refused
  bool bridge_named_estop_durability;
  bool localization_named_state_durability;
  bool any_health_names_incompatible;
  char health_incompatible_text[256];
} Probe;

static double monotonicNow(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static void fail(const char* format, ...) __attribute__((format(printf, 1, 2)));

static void fail(const char* format, ...) {
  va_list args;
  va_start(args, format);
  fputs("FAIL: ", stdout);
  vprintf(format, args);
  fputc('\n', stdout);
  va_end(args);
  fflush(stdout);
}

static const char* policyName(uint32_t id) {
  switch (id) {
    case DDS_DURABILITY_QOS_POLICY_ID:
      return "DURABILITY";
    case DDS_PRESENTATION_QOS_POLICY_ID:
      return "PRESENTATION";
    case DDS_DEADLINE_QOS_POLICY_ID:
      return "DEADLINE";
    case DDS_LATENCYBUDGET_QOS_POLICY_ID:
      return "LATENCY_BUDGET";
    case DDS_OWNERSHIP_QOS_POLICY_ID:
      return "OWNERSHIP";
    case DDS_LIVELINESS_QOS_POLICY_ID:
      return "LIVELINESS";
    case DDS_PARTITION_QOS_POLICY_ID:
      return "PARTITION";
    case DDS_RELIABILITY_QOS_POLICY_ID:
      return "RELIABILITY";
    case DDS_DESTINATIONORDER_QOS_POLICY_ID:
      return "DESTINATION_ORDER";
    case DDS_DATA_REPRESENTATION_QOS_POLICY_ID:
      return "DATA_REPRESENTATION";
    case DDS_TYPE_CONSISTENCY_ENFORCEMENT_QOS_POLICY_ID:
      return "TYPE_CONSISTENCY_ENFORCEMENT";
    default:
      return "another policy";
  }
}

static Robot* findRobot(Probe* p, int32_t id) {
  for (int i = 0; i < p->robot_count; ++i) {
    if (p->robots[i].id == id) return &p->robots[i];
  }
  return NULL;
}

/// A topic of the lab: the idlc descriptor with the DDS type name the Fast DDS side uses
/// (dds_create_topic copies what it needs from the descriptor).
static dds_entity_t createTopic(dds_entity_t participant, const dds_topic_descriptor_t* generated,
                                const char* type_name, const char* topic_name) {
  const dds_topic_descriptor_t renamed = {
      .m_size = generated->m_size,
      .m_align = generated->m_align,
      .m_flagset = generated->m_flagset,
      .m_nkeys = generated->m_nkeys,
      .m_typename = type_name,
      .m_keys = generated->m_keys,
      .m_nops = generated->m_nops,
      .m_ops = generated->m_ops,
      .m_meta = generated->m_meta,
      .type_information = generated->type_information,
      .type_mapping = generated->type_mapping,
      .restrict_data_representation = generated->restrict_data_representation};
  const dds_entity_t topic = dds_create_topic(participant, &renamed, topic_name, NULL, NULL);
  if (topic < 0) fail("dds_create_topic %s: %s", topic_name, dds_strretcode(topic));
  return topic;
}

// The QoS of idl/README.md for a foreign endpoint. Everything not set here keeps Cyclone's
// default, which is also the DDS default (deadline and liveliness lease infinite, liveliness
// AUTOMATIC, destination order by reception, shared ownership). History is not matched: the
// probe keeps kObservedDepth samples per robot, so that a slow wake-up cannot hide a command.

enum { kObservedDepth = 16 };

/// RobotState reader: volatile, shared ownership. Best effort would match too; reliable is what
/// the agents use.
static dds_qos_t* robotStateReaderQos(void) {
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
  dds_qset_durability(qos, DDS_DURABILITY_VOLATILE);
  dds_qset_ownership(qos, DDS_OWNERSHIP_SHARED);
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, kObservedDepth);
  dds_qset_deadline(qos, DDS_INFINITY);
  dds_qset_liveliness(qos, DDS_LIVELINESS_AUTOMATIC, DDS_INFINITY);
  return qos;
}

/// WheelCommand reader: EXCLUSIVE ownership (the agents' writers are exclusive; a shared reader
/// is refused with OWNERSHIP), volatile, deadline >= 200 ms (infinite here), liveliness lease
/// >= 500 ms (infinite here).
static dds_qos_t* wheelCommandReaderQos(bool shared) {
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
  dds_qset_durability(qos, DDS_DURABILITY_VOLATILE);
  dds_qset_ownership(qos, shared ? DDS_OWNERSHIP_SHARED : DDS_OWNERSHIP_EXCLUSIVE);
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, kObservedDepth);
  dds_qset_deadline(qos, DDS_INFINITY);
  dds_qset_liveliness(qos, DDS_LIVELINESS_AUTOMATIC, DDS_INFINITY);
  return qos;
}

/// Health reader: reliable + transient local (the last Health of every service at once).
static dds_qos_t* healthReaderQos(void) {
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
  dds_qset_durability(qos, DDS_DURABILITY_TRANSIENT_LOCAL);
  dds_qset_ownership(qos, DDS_OWNERSHIP_SHARED);
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 1);
  return qos;
}

/// EmergencyStop writer: RELIABLE and TRANSIENT_LOCAL (the agents and the bridge request
/// both; a volatile writer is refused with DURABILITY), keep-last 1, shared ownership, no
/// deadline, liveliness AUTOMATIC.
static dds_qos_t* emergencyStopWriterQos(bool volatile_writer) {
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
  dds_qset_durability(qos,
                      volatile_writer ? DDS_DURABILITY_VOLATILE : DDS_DURABILITY_TRANSIENT_LOCAL);
  dds_qset_ownership(qos, DDS_OWNERSHIP_SHARED);
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 1);
  dds_qset_deadline(qos, DDS_INFINITY);
  dds_qset_liveliness(qos, DDS_LIVELINESS_AUTOMATIC, DDS_INFINITY);
  return qos;
}

static bool createEntities(Probe* p) {
  p->participant = dds_create_participant((dds_domainid_t)p->domain, NULL, NULL);
  if (p->participant < 0) {
    fail("dds_create_participant on domain %d: %s", p->domain, dds_strretcode(p->participant));
    return false;
  }
  const dds_entity_t state_topic =
      createTopic(p->participant, &hrvo_msgs_msg_RobotState_desc,
                  "hrvo_msgs::msg::dds_::RobotState_", "rt/hrvo/robot_state");
  const dds_entity_t command_topic =
      createTopic(p->participant, &hrvo_msgs_msg_WheelCommand_desc,
                  "hrvo_msgs::msg::dds_::WheelCommand_", "rt/hrvo/wheel_command");
  const dds_entity_t health_topic = createTopic(p->participant, &hrvo_msgs_msg_Health_desc,
                                                "hrvo_msgs::msg::dds_::Health_", "rt/hrvo/health");
  const dds_entity_t estop_topic =
      createTopic(p->participant, &hrvo_msgs_msg_EmergencyStop_desc,
                  "hrvo_msgs::msg::dds_::EmergencyStop_", "rt/hrvo/emergency_stop");
  if (state_topic < 0 || command_topic < 0 || health_topic < 0 || estop_topic < 0) return false;

  p->waitset = dds_create_waitset(p->participant);
  dds_qos_t* qos = robotStateReaderQos();
  p->state_reader = dds_create_reader(p->participant, state_topic, qos, NULL);
  dds_delete_qos(qos);
  if (p->state_transient_local) {
    qos = robotStateReaderQos();
    dds_qset_durability(qos, DDS_DURABILITY_TRANSIENT_LOCAL);
    p->transient_state_reader = dds_create_reader(p->participant, state_topic, qos, NULL);
    dds_delete_qos(qos);
    if (p->transient_state_reader < 0) {
      fail("creating the transient-local RobotState reader failed");
      return false;
    }
    dds_set_status_mask(p->transient_state_reader, DDS_REQUESTED_INCOMPATIBLE_QOS_STATUS);
    dds_waitset_attach(p->waitset, p->transient_state_reader, p->transient_state_reader);
  }
  qos = wheelCommandReaderQos(p->command_shared);
  p->command_reader = dds_create_reader(p->participant, command_topic, qos, NULL);
  dds_delete_qos(qos);
  qos = healthReaderQos();
  p->health_reader = dds_create_reader(p->participant, health_topic, qos, NULL);
  dds_delete_qos(qos);
  qos = emergencyStopWriterQos(p->estop_volatile);
  p->estop_writer = dds_create_writer(p->participant, estop_topic, qos, NULL);
  dds_delete_qos(qos);
  if (p->state_reader < 0 || p->command_reader < 0 || p->health_reader < 0 || p->estop_writer < 0) {
    fail("creating the readers and the writer failed");
    return false;
  }

  const dds_entity_t readers[] = {p->state_reader, p->command_reader, p->health_reader};
  for (size_t i = 0; i < sizeof readers / sizeof readers[0]; ++i) {
    const dds_entity_t condition = dds_create_readcondition(readers[i], DDS_ANY_STATE);
    dds_waitset_attach(p->waitset, condition, readers[i]);
    dds_set_status_mask(readers[i], DDS_REQUESTED_INCOMPATIBLE_QOS_STATUS);
    dds_waitset_attach(p->waitset, readers[i], readers[i]);
  }
  dds_set_status_mask(p->estop_writer,
                      DDS_PUBLICATION_MATCHED_STATUS | DDS_OFFERED_INCOMPATIBLE_QOS_STATUS);
  dds_waitset_attach(p->waitset, p->estop_writer, p->estop_writer);
  return true;
}

static double sinceEngage(const Probe* p, double now) { return now - p->engage_time; }

static void onState(Probe* p, const hrvo_msgs_msg_RobotState* s, double now) {
  ++p->states_read;
  if (p->first_state == 0.0) p->first_state = now;
  Robot* r = findRobot(p, s->robot_id);
  if (r == NULL || !isfinite(s->vx) || !isfinite(s->vy)) return;
  const double speed = hypot(s->vx, s->vy);
  r->last_speed = speed;
  if (p->phase == kPhaseWaitDriving) {
    if (speed > kDrivingSpeed) r->seen_driving = true;
    r->speed_at_engage = speed;
  } else if (p->phase == kPhaseEngaged) {
    if (r->standing_after < 0.0 && speed <= kStandingSpeed) {
      r->standing_after = sinceEngage(p, now);
      r->standing_x = s->x;
      r->standing_y = s->y;
    } else if (r->standing_after >= 0.0) {
      const double drift = hypot(s->x - r->standing_x, s->y - r->standing_y);
      if (drift > r->max_drift) r->max_drift = drift;
    }
  }
}

static void onCommand(Probe* p, const hrvo_msgs_msg_WheelCommand* c, double now) {
  ++p->commands_read;
  if (p->first_command == 0.0) p->first_command = now;
  Robot* r = findRobot(p, c->robot_id);
  if (r == NULL) return;
  const double wheel = fmax(fabs(c->left_speed), fabs(c->right_speed));
  if (!isfinite(wheel)) return;
  if (p->phase == kPhaseWaitDriving) {
    if (wheel > kDrivingSpeed) r->commanded_to_drive = true;
  } else if (p->phase == kPhaseEngaged) {
    ++r->commands_while_engaged;
    if (r->command_zero_after < 0.0 && wheel <= kStoppedWheelSpeed) {
      r->command_zero_after = sinceEngage(p, now);
    } else if (r->command_zero_after >= 0.0 && wheel > kStoppedWheelSpeed) {
      ++r->nonzero_after_zero;
      if (wheel > r->max_wheel_after_zero) r->max_wheel_after_zero = wheel;
    }
    if (wheel > kDrivingSpeed && sinceEngage(p, now) > p->stop_within) ++r->driving_after_window;
  } else if (p->phase == kPhaseReleased) {
    if (r->driving_again_after < 0.0 && wheel > kDrivingSpeed) {
      r->driving_again_after = now - p->release_time;
    }
  }
}

static void onHealth(Probe* p, const hrvo_msgs_msg_Health* h) {
  ++p->health_read;
  const char* error = h->last_error != NULL ? h->last_error : "";
  if (strstr(error, "incompatible QoS") != NULL && !p->any_health_names_incompatible) {
    p->any_health_names_incompatible = true;
    snprintf(p->health_incompatible_text, sizeof p->health_incompatible_text, "%s: %s",
             h->instance != NULL ? h->instance : "?", error);
    printf("health: %s\n", p->health_incompatible_text);
  }
  if (h->service != NULL && strcmp(h->service, "bridge") == 0 &&
      strstr(error, "rt/hrvo/emergency_stop") != NULL && strstr(error, "DURABILITY") != NULL) {
    p->bridge_named_estop_durability = true;
  }
  if (h->service != NULL && strcmp(h->service, "localization") == 0 &&
      strstr(error, "rt/hrvo/robot_state") != NULL && strstr(error, "DURABILITY") != NULL) {
    p->localization_named_state_durability = true;
  }
}

static void takeAll(Probe* p, dds_entity_t reader, double now) {
  void* samples[kMaxTake] = {NULL};
  dds_sample_info_t infos[kMaxTake];
  for (;;) {
    const dds_return_t n = dds_take(reader, samples, infos, kMaxTake, kMaxTake);
    if (n <= 0) return;
    for (dds_return_t i = 0; i < n; ++i) {
      if (!infos[i].valid_data) continue;
      if (reader == p->state_reader) {
        onState(p, samples[i], now);
      } else if (reader == p->command_reader) {
        onCommand(p, samples[i], now);
      } else {
        onHealth(p, samples[i]);
      }
    }
    dds_return_loan(reader, samples, n);
    if (n < kMaxTake) return;
  }
}

/// Reads the incompatible-QoS status of one of our endpoints; says each new refusal once.
static void checkIncompatible(Probe* p, int index, const char* what, uint32_t total,
                              uint32_t last_policy) {
  if (total <= p->incompatible_seen[index]) return;
  printf("cyclone: %s: %u remote endpoint(s) refused, last for %s\n", what,
         total - p->incompatible_seen[index], policyName(last_policy));
  p->incompatible_seen[index] = total;
  const bool broken_on_purpose = (index == 1 && p->command_shared) ||
                                 (index == 3 && p->estop_volatile) ||
                                 (index == 4 && p->state_transient_local);
  if (!broken_on_purpose) p->contract_broken = true;
}

/// Waits up to `timeout` s for data or a status change, then takes every sample and reads the
/// statuses.
static void pump(Probe* p, double timeout) {
  if (timeout < 0.0) timeout = 0.0;
  const dds_return_t triggered =
      dds_waitset_wait(p->waitset, NULL, 0, (dds_duration_t)(timeout * 1e9));
  if (triggered > 0) {
    ++p->wakes;
  } else {
    ++p->timeouts;
  }
  const double now = monotonicNow();
  takeAll(p, p->state_reader, now);
  takeAll(p, p->command_reader, now);
  takeAll(p, p->health_reader, now);
  dds_requested_incompatible_qos_status_t requested;
  if (dds_get_requested_incompatible_qos_status(p->state_reader, &requested) == DDS_RETCODE_OK) {
    checkIncompatible(p, 0, "rt/hrvo/robot_state reader", requested.total_count,
                      requested.last_policy_id);
  }
  if (dds_get_requested_incompatible_qos_status(p->command_reader, &requested) == DDS_RETCODE_OK) {
    checkIncompatible(p, 1, "rt/hrvo/wheel_command reader", requested.total_count,
                      requested.last_policy_id);
  }
  if (dds_get_requested_incompatible_qos_status(p->health_reader, &requested) == DDS_RETCODE_OK) {
    checkIncompatible(p, 2, "rt/hrvo/health reader", requested.total_count,
                      requested.last_policy_id);
  }
  dds_offered_incompatible_qos_status_t offered;
  if (dds_get_offered_incompatible_qos_status(p->estop_writer, &offered) == DDS_RETCODE_OK) {
    checkIncompatible(p, 3, "rt/hrvo/emergency_stop writer", offered.total_count,
                      offered.last_policy_id);
  }
  if (p->transient_state_reader != 0) {
    void* samples[kMaxTake] = {NULL};
    dds_sample_info_t infos[kMaxTake];
    const dds_return_t n = dds_take(p->transient_state_reader, samples, infos, kMaxTake, kMaxTake);
    if (n > 0) {
      p->transient_states_read += n;
      dds_return_loan(p->transient_state_reader, samples, n);
    }
    if (dds_get_requested_incompatible_qos_status(p->transient_state_reader, &requested) ==
        DDS_RETCODE_OK) {
      checkIncompatible(p, 4, "rt/hrvo/robot_state transient-local reader", requested.total_count,
                        requested.last_policy_id);
    }
  }
  dds_publication_matched_status_t matched;
  dds_get_publication_matched_status(p->estop_writer, &matched);
}

static uint32_t estopReaders(const Probe* p) {
  dds_publication_matched_status_t matched;
  if (dds_get_publication_matched_status(p->estop_writer, &matched) != DDS_RETCODE_OK) return 0;
  return matched.current_count;
}

static bool everyRobot(const Probe* p, bool (*predicate)(const Probe*, const Robot*)) {
  for (int i = 0; i < p->robot_count; ++i) {
    if (!predicate(p, &p->robots[i])) return false;
  }
  return true;
}

/// Commanded to drive, seen driving, and now estimated at --engage-speed or faster.
static bool isCruising(const Probe* p, const Robot* r) {
  return r->commanded_to_drive && r->seen_driving && r->last_speed >= p->engage_speed;
}
static bool isStopped(const Probe* p, const Robot* r) {
  (void)p;
  return r->command_zero_after >= 0.0 && r->standing_after >= 0.0;
}
static bool isDrivingAgain(const Probe* p, const Robot* r) {
  (void)p;
  return r->driving_again_after >= 0.0;
}
static bool keepsDriving(const Probe* p, const Robot* r) {
  (void)p;
  return r->driving_after_window > 0;
}

static bool writeEmergencyStop(Probe* p, bool engaged) {
  hrvo_msgs_msg_EmergencyStop sample;
  memset(&sample, 0, sizeof sample);
  sample.engaged = engaged;
  sample.reason = engaged ? "cyclone interop test" : "";
  struct timespec wall;
  clock_gettime(CLOCK_REALTIME, &wall);
  sample.stamp.sec = (int32_t)wall.tv_sec;
  sample.stamp.nanosec = (uint32_t)wall.tv_nsec;
  const dds_return_t rc = dds_write(p->estop_writer, &sample);
  if (rc != DDS_RETCODE_OK) {
    fail("dds_write EmergencyStop: %s", dds_strretcode(rc));
    return false;
  }
  return true;
}

static void printRobotsWaiting(const Probe* p) {
  for (int i = 0; i < p->robot_count; ++i) {
    const Robot* r = &p->robots[i];
    printf("  robot %d: %s, %s, last estimated speed %.3f m/s\n", r->id,
           r->commanded_to_drive ? "commanded to drive" : "no driving WheelCommand",
           r->seen_driving ? "seen driving" : "no driving RobotState", r->last_speed);
  }
}

/// Until every robot drives at --engage-speed or faster at once (and, keeping the contract, the
/// stop writer has every reader).
static bool waitUntilDriving(Probe* p) {
  const double deadline = monotonicNow() + p->startup_timeout;
  for (;;) {
    const bool driving = everyRobot(p, isCruising);
    const bool readers =
        p->estop_volatile || estopReaders(p) >= (uint32_t)p->expected_estop_readers;
    const bool estop_refusal_seen =
        !p->estop_volatile || (p->incompatible_seen[3] >= (uint32_t)p->expected_estop_readers &&
                               p->bridge_named_estop_durability);
    const bool state_refusal_seen =
        !p->state_transient_local ||
        (p->incompatible_seen[4] >= 1 && p->localization_named_state_durability);
    const bool refusal_seen = !p->expect_refused || (estop_refusal_seen && state_refusal_seen);
    if (p->contract_broken) {
      fail("an endpoint with the documented QoS was refused (see the cyclone: lines)");
      return false;
    }
    if (driving && readers && refusal_seen) return true;
    const double now = monotonicNow();
    if (now >= deadline) {
      fail(
          "not every robot at %.2f m/s%s within %.0f s: %ld RobotState, %ld WheelCommand, "
          "%ld Health samples read; EmergencyStop writer matched %u of %d readers, refused by "
          "%u%s%s",
          p->engage_speed, p->expect_refused ? " and every refusal named" : "", p->startup_timeout,
          p->states_read, p->commands_read, p->health_read, estopReaders(p),
          p->expected_estop_readers, p->incompatible_seen[3],
          p->expect_refused && p->estop_volatile && !p->bridge_named_estop_durability
              ? "; no bridge Health named rt/hrvo/emergency_stop and DURABILITY"
              : "",
          p->expect_refused && p->state_transient_local && !p->localization_named_state_durability
              ? "; no localization Health named rt/hrvo/robot_state and DURABILITY"
              : "");
      printRobotsWaiting(p);
      return false;
    }
    pump(p, fmin(deadline - now, 0.5));
  }
}

static bool checkStopped(Probe* p) {
  p->phase = kPhaseEngaged;
  p->engage_time = monotonicNow();
  if (!writeEmergencyStop(p, true)) return false;
  printf("engaged the emergency stop (estimated speeds before:");
  for (int i = 0; i < p->robot_count; ++i) printf(" %.3f", p->robots[i].speed_at_engage);
  printf(" m/s)\n");
  const double bound = fmax(p->stop_within, p->stand_within);
  const double deadline = p->engage_time + bound;
  double all_stopped_at = -1.0;
  for (;;) {
    const double now = monotonicNow();
    if (all_stopped_at < 0.0 && everyRobot(p, isStopped)) all_stopped_at = now;
    if (all_stopped_at >= 0.0 && now >= all_stopped_at + p->hold) break;
    if (all_stopped_at < 0.0 && now >= deadline) break;
    const double until = all_stopped_at >= 0.0 ? all_stopped_at + p->hold : deadline;
    pump(p, fmin(until - now, 0.2));
  }
  bool ok = true;
  for (int i = 0; i < p->robot_count; ++i) {
    const Robot* r = &p->robots[i];
    char zero[32] = "never";
    char standing[32] = "never";
    if (r->command_zero_after >= 0.0) {
      snprintf(zero, sizeof zero, "after %.0f ms", 1e3 * r->command_zero_after);
    }
    if (r->standing_after >= 0.0) {
      snprintf(standing, sizeof standing, "after %.0f ms", 1e3 * r->standing_after);
    }
    printf(
        "robot %d: commands zero %s, estimate standing (<= %.2f m/s) %s; %ld commands while "
        "engaged, drift while standing %.1f mm\n",
        r->id, zero, kStandingSpeed, standing, r->commands_while_engaged, 1e3 * r->max_drift);
    if (r->command_zero_after < 0.0 || r->command_zero_after > p->stop_within) {
      fail("robot %d: no zero WheelCommand within %.1f s of the stop (last estimate %.3f m/s)",
           r->id, p->stop_within, r->last_speed);
      ok = false;
    }
    if (r->standing_after < 0.0 || r->standing_after > p->stand_within) {
      fail("robot %d: estimated speed not <= %.2f m/s within %.1f s of the stop (last %.3f m/s)",
           r->id, kStandingSpeed, p->stand_within, r->last_speed);
      ok = false;
    }
    if (r->nonzero_after_zero > 0) {
      fail("robot %d: %ld commands drove again (up to %.3f m/s) while the stop was engaged", r->id,
           r->nonzero_after_zero, r->max_wheel_after_zero);
      ok = false;
    }
    if (r->max_drift > kMaxStandingDrift) {
      fail("robot %d: moved %.1f mm while stopped", r->id, 1e3 * r->max_drift);
      ok = false;
    }
  }
  return ok;
}

static bool checkDrivesAgain(Probe* p) {
  p->phase = kPhaseReleased;
  p->release_time = monotonicNow();
  if (!writeEmergencyStop(p, false)) return false;
  const double deadline = p->release_time + p->resume_within;
  while (!everyRobot(p, isDrivingAgain)) {
    const double now = monotonicNow();
    if (now >= deadline) {
      fail("released the stop, but not every robot was commanded to drive within %.1f s",
           p->resume_within);
      return false;
    }
    pump(p, fmin(deadline - now, 0.2));
  }
  printf("released the stop: every robot commanded to drive again within");
  double latest = 0.0;
  for (int i = 0; i < p->robot_count; ++i) latest = fmax(latest, p->robots[i].driving_again_after);
  printf(" %.0f ms\n", 1e3 * latest);
  return true;
}

/// --expect refused: what the lab cannot hear changes nothing. A refused stop leaves every robot
/// driving; a refused RobotState reader gets no sample.
static bool checkRefused(Probe* p) {
  bool ok = true;
  if (p->estop_volatile) {
    p->phase = kPhaseEngaged;
    p->engage_time = monotonicNow();
    if (!writeEmergencyStop(p, true)) return false;
    // An observation window, not a synchronisation: the claim is that nothing stops in it.
    const double deadline = p->engage_time + p->stop_within + 1.0;
    while (!everyRobot(p, keepsDriving)) {
      const double now = monotonicNow();
      if (now >= deadline) break;
      pump(p, fmin(deadline - now, 0.2));
    }
    for (int i = 0; i < p->robot_count; ++i) {
      const Robot* r = &p->robots[i];
      printf("robot %d: %ld driving commands more than %.1f s after the refused stop\n", r->id,
             r->driving_after_window, p->stop_within);
      if (r->driving_after_window == 0) {
        fail("robot %d stopped although the volatile stop should have been refused", r->id);
        ok = false;
      }
    }
    if (estopReaders(p) != 0) {
      fail("the volatile EmergencyStop writer matched %u readers", estopReaders(p));
      ok = false;
    }
  }
  if (p->state_transient_local) {
    dds_subscription_matched_status_t matched;
    dds_get_subscription_matched_status(p->transient_state_reader, &matched);
    printf(
        "transient-local RobotState reader: %u writers matched, %ld samples (the documented "
        "reader: %ld)\n",
        matched.current_count, p->transient_states_read, p->states_read);
    if (matched.current_count != 0 || p->transient_states_read != 0) {
      fail("the transient-local RobotState reader matched %u writers and read %ld samples",
           matched.current_count, p->transient_states_read);
      ok = false;
    }
  }
  return ok;
}

static int usage(const char* message) {
  fprintf(stderr,
          "cyclone_estop_probe: %s\n"
          "usage: cyclone_estop_probe --domain N --robots ID[,ID...] [--estop-readers N]\n"
          "       [--estop-writer documented|volatile] [--command-reader documented|shared]\n"
          "       [--state-reader documented|transient-local]\n"
          "       [--expect stop|refused] [--startup-timeout S] [--stop-within S]\n"
          "       [--stand-within S] [--hold S] [--resume-within S] [--engage-speed M_S]\n",
          message);
  return 2;
}

static bool parseInt(const char* text, int* out) {
  char* end = NULL;
  const long value = strtol(text, &end, 10);
  if (end == text || *end != '\0' || value < 0 || value > 1000000) return false;
  *out = (int)value;
  return true;
}

static bool parseNonNegative(const char* text, double* out) {
  char* end = NULL;
  const double value = strtod(text, &end);
  if (end == text || *end != '\0' || !isfinite(value) || value < 0.0) return false;
  *out = value;
  return true;
}

int main(int argc, char** argv) {
  static Probe probe;
  Probe* p = &probe;
  p->domain = -1;
  p->expected_estop_readers = -1;
  p->startup_timeout = 150.0;
  p->stop_within = 1.0;
  p->stand_within = 3.0;
  p->hold = 2.0;
  p->resume_within = 5.0;
  p->engage_speed = 0.2;
  for (int i = 1; i < argc; ++i) {
    const char* flag = argv[i];
    if (i + 1 >= argc) return usage("missing value");
    const char* value = argv[++i];
    if (strcmp(flag, "--domain") == 0) {
      if (!parseInt(value, &p->domain)) return usage("bad --domain");
    } else if (strcmp(flag, "--robots") == 0) {
      char* list = strdup(value);
      for (char* token = strtok(list, ","); token != NULL; token = strtok(NULL, ",")) {
        if (p->robot_count == kMaxRobots) return usage("too many robots");
        Robot* r = &p->robots[p->robot_count++];
        memset(r, 0, sizeof *r);
        if (!parseInt(token, &r->id)) return usage("bad robot id in --robots");
        r->command_zero_after = r->standing_after = r->driving_again_after = -1.0;
      }
      free(list);
    } else if (strcmp(flag, "--estop-readers") == 0) {
      if (!parseInt(value, &p->expected_estop_readers)) return usage("bad --estop-readers");
    } else if (strcmp(flag, "--estop-writer") == 0) {
      if (strcmp(value, "documented") != 0 && strcmp(value, "volatile") != 0) {
        return usage("--estop-writer takes documented or volatile");
      }
      p->estop_volatile = strcmp(value, "volatile") == 0;
    } else if (strcmp(flag, "--command-reader") == 0) {
      if (strcmp(value, "documented") != 0 && strcmp(value, "shared") != 0) {
        return usage("--command-reader takes documented or shared");
      }
      p->command_shared = strcmp(value, "shared") == 0;
    } else if (strcmp(flag, "--state-reader") == 0) {
      if (strcmp(value, "documented") != 0 && strcmp(value, "transient-local") != 0) {
        return usage("--state-reader takes documented or transient-local");
      }
      p->state_transient_local = strcmp(value, "transient-local") == 0;
    } else if (strcmp(flag, "--expect") == 0) {
      if (strcmp(value, "stop") != 0 && strcmp(value, "refused") != 0) {
        return usage("--expect takes stop or refused");
      }
      p->expect_refused = strcmp(value, "refused") == 0;
    } else if (strcmp(flag, "--startup-timeout") == 0) {
      if (!parseNonNegative(value, &p->startup_timeout)) return usage("bad --startup-timeout");
    } else if (strcmp(flag, "--stop-within") == 0) {
      if (!parseNonNegative(value, &p->stop_within)) return usage("bad --stop-within");
    } else if (strcmp(flag, "--stand-within") == 0) {
      if (!parseNonNegative(value, &p->stand_within)) return usage("bad --stand-within");
    } else if (strcmp(flag, "--hold") == 0) {
      if (!parseNonNegative(value, &p->hold)) return usage("bad --hold");
    } else if (strcmp(flag, "--engage-speed") == 0) {
      if (!parseNonNegative(value, &p->engage_speed)) return usage("bad --engage-speed");
    } else if (strcmp(flag, "--resume-within") == 0) {
      if (!parseNonNegative(value, &p->resume_within)) return usage("bad --resume-within");
    } else {
      return usage("unknown flag");
    }
  }
  if (p->domain < 0 || p->domain > 232) return usage("--domain in [0, 232] is required");
  if (p->robot_count == 0) return usage("--robots is required");
  if (p->expected_estop_readers < 0) p->expected_estop_readers = p->robot_count + 1;
  if (p->expect_refused && !p->estop_volatile && !p->state_transient_local) {
    return usage(
        "--expect refused goes with --estop-writer volatile or --state-reader "
        "transient-local");
  }

  if (!createEntities(p)) return 1;
  printf("cyclone: joined domain %d; waiting for %d robots to drive\n", p->domain, p->robot_count);
  fflush(stdout);
  const double start = monotonicNow();
  bool ok = waitUntilDriving(p);
  if (ok) {
    printf(
        "under way after %.1f s (first RobotState after %.1f s, first WheelCommand after "
        "%.1f s): %ld RobotState and %ld WheelCommand samples read, EmergencyStop writer "
        "matched %u readers\n",
        monotonicNow() - start, p->first_state - start, p->first_command - start, p->states_read,
        p->commands_read, estopReaders(p));
    if (p->expect_refused) {
      if (p->estop_volatile) {
        printf(
            "the volatile stop was refused by %u readers; a bridge Health names "
            "rt/hrvo/emergency_stop and DURABILITY\n",
            p->incompatible_seen[3]);
      }
      if (p->state_transient_local) {
        printf(
            "the transient-local RobotState reader was refused by %u writer(s); a "
            "localization Health names rt/hrvo/robot_state and DURABILITY\n",
            p->incompatible_seen[4]);
      }
      ok = checkRefused(p);
    } else {
      ok = checkStopped(p) && checkDrivesAgain(p);
    }
  }
  if (ok && !p->expect_refused && p->any_health_names_incompatible) {
    fail("a service reports an incompatible endpoint: %s", p->health_incompatible_text);
    ok = false;
  }
  printf(
      "read %ld RobotState, %ld WheelCommand, %ld Health samples in %.1f s (%ld wake-ups, %ld "
      "timeouts)\n",
      p->states_read, p->commands_read, p->health_read, monotonicNow() - start, p->wakes,
      p->timeouts);
  printf("%s\n", ok ? "PASS" : "FAILED");
  fflush(stdout);
  dds_delete(p->participant);
  return ok ? 0 : 1;
}
