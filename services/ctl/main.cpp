// SPDX-License-Identifier: Apache-2.0
// hrvo-ctl: operate a running lab over DDS: the emergency stop, goals, the lab's status, and any
// topic as JSON lines. Usage: hrvo-ctl --help.

#include <cmath>
#include <csignal>
#include <cstdint>
#include <filesystem>
#include <iostream>
#include <limits>

#include "ctl_commands.h"
#include "ctl_config.h"
#include "hrvo/base/guarded_main.h"
#include "hrvo/cli/command_line.h"
#include "hrvo/cli/validators.h"
#include "hrvo/dds/dds.h"

namespace {

namespace ctl = hrvo::ctl;
namespace cli = hrvo::cli;
using std::chrono::milliseconds;

milliseconds toMilliseconds(double seconds) {
  return milliseconds(static_cast<long long>(std::llround(seconds * 1000.0)));
}

/// One of echoTopics() or its DDS name (rt/hrvo/...); the short names when neither.
CLI::Validator echoTopicCheck() {
  const CLI::Validator short_names = cli::oneOf(ctl::echoTopics());
  return CLI::Validator(
      [short_names](std::string& text) {
        return ctl::isEchoTopic(text) ? std::string() : short_names(text);
      },
      short_names.get_description());
}

int run(int argc, char** argv) {
  CLI::App app{"Operate a running HRVO lab over DDS: the emergency stop, goals, the lab's status, "
               "and any topic as JSON lines. Exit status: 0 done, 1 nothing answered within the "
               "timeout (or DDS failed), 2 bad arguments or settings.",
               "hrvo-ctl"};
  cli::applyHouseConventions(app);
  app.require_subcommand(1);
  app.fallthrough();  // the global options may also follow the subcommand
  std::string config_file;
  std::optional<int> domain;
  double timeout = 5.0;
  app.add_option("--config", config_file,
                 "settings file with a dds: section (default " + ctl::kInstalledConfig.string() +
                     "; a simulated lab writes OUT/config/ctl.yaml)");
  app.add_option("--domain", domain, "DDS domain id, over the file and HRVO_DDS_DOMAIN")
      ->check(cli::integerIn(0, hrvo::dds::kMaxDomainId));
  app.add_option("--timeout", timeout, "[s] how long to wait for the lab to answer (default 5)")
      ->check(cli::numberIn(0.1, 600.0));

  CLI::App* estop = app.add_subcommand("estop", "engage or release every robot's emergency stop");
  std::string action;
  std::string reason = "operator";
  estop->add_option("ACTION", action, "engage | release")
      ->required()
      ->check(cli::oneOf({"engage", "release"}));
  estop->add_option("--reason", reason, "why, for the logs (default 'operator')");

  CLI::App* goal = app.add_subcommand("goal", "give one robot a new goal on the floor");
  int robot = 0;
  double x = 0.0;
  double y = 0.0;
  double speed = 0.25;
  goal->add_option("ROBOT", robot, "robot id")
      ->required()
      ->check(cli::integerIn(0, std::numeric_limits<std::int32_t>::max()));
  goal->add_option("X", x, "[m] goal x in the floor frame")->required()->check(cli::finiteNumber());
  goal->add_option("Y", y, "[m] goal y in the floor frame")->required()->check(cli::finiteNumber());
  goal->add_option("--speed", speed, "[m/s] preferred speed on the way (default 0.25)")
      ->check(cli::numberIn(0.01, 0.5));

  CLI::App* status = app.add_subcommand("status", "every robot's state, link, mode and battery, "
                                                  "and every service's Health");
  bool watch = false;
  double listen = 2.0;
  status->add_flag("--watch", watch, "print again every second until Ctrl-C");
  status->add_option("--listen", listen, "[s] listen this long before printing (default 2)")
      ->check(cli::numberIn(0.0, 60.0));

  CLI::App* echo = app.add_subcommand("echo", "print a topic's samples as JSON lines");
  std::string topic;
  std::optional<long> count;
  echo->add_option("TOPIC", topic, "the topic, or its DDS name (rt/hrvo/...)")
      ->required()
      ->check(echoTopicCheck());
  echo->add_option("--count", count, "exit after this many samples")
      ->check(cli::integerIn(1, 1LL << 40));
  if (const auto exit_status = cli::parse(app, argc, argv)) return *exit_status;

  ctl::CtlConfig config;
  try {
    if (config_file.empty()) {
      if (!std::filesystem::exists(ctl::kInstalledConfig)) {
        return cli::reportBadArgument(app, "no " + ctl::kInstalledConfig.string() +
                                               " (the systemd deployment installs it): give "
                                               "--config FILE");
      }
      config_file = ctl::kInstalledConfig.string();
    }
    config = ctl::loadCtlConfig(config_file);
    config.dds = hrvo::dds::applyEnvironment(config.dds);
    if (domain) config.dds.domain_id = *domain;
  } catch (const std::exception& error) {
    std::cerr << "hrvo-ctl: " << error.what() << '\n';
    return cli::kExitBadArguments;
  }

  std::signal(SIGINT, [](int) { ctl::g_interrupted = true; });
  std::signal(SIGTERM, [](int) { ctl::g_interrupted = true; });
  hrvo::dds::Participant participant(config.dds, "hrvo_ctl");
  ctl::Timing timing;
  timing.timeout = toMilliseconds(timeout);
  if (estop->parsed()) {
    return ctl::emergencyStop(participant, action == "engage", reason, timing, std::cout,
                              std::cerr);
  }
  if (goal->parsed()) {
    hrvo_msgs::msg::Goal sample;
    sample.robot_id(robot);
    sample.stamp(hrvo::dds::nowStamp());
    sample.x(x);
    sample.y(y);
    sample.preferred_speed(speed);
    return ctl::sendGoal(participant, sample, timing, std::cout, std::cerr);
  }
  if (status->parsed()) {
    return ctl::showStatus(participant, toMilliseconds(listen), watch, timing, std::cout,
                           std::cerr);
  }
  return ctl::echoTopic(participant, topic, count, timing, std::cout, std::cerr);
}

}  // namespace

int main(int argc, char** argv) {
  return hrvo::base::guardedMain("hrvo-ctl", [&] { return run(argc, argv); });
}
