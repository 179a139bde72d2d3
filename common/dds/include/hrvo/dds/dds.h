// SPDX-License-Identifier: Apache-2.0
#pragma once

// Everything a service needs to talk DDS: participant, typed writers and readers, topic
// contract, stamps and the message types.

#include <hrvo_msgs/msg/CameraFrame.h>
#include <hrvo_msgs/msg/EmergencyStop.h>
#include <hrvo_msgs/msg/Goal.h>
#include <hrvo_msgs/msg/Health.h>
#include <hrvo_msgs/msg/RobotState.h>
#include <hrvo_msgs/msg/RobotTelemetry.h>
#include <hrvo_msgs/msg/WheelCommand.h>

#include "hrvo/dds/error.h"
#include "hrvo/dds/id_lanes.h"
#include "hrvo/dds/participant.h"
#include "hrvo/dds/participant_config.h"
#include "hrvo/dds/reader.h"
#include "hrvo/dds/status.h"
#include "hrvo/dds/time.h"
#include "hrvo/dds/topics.h"
#include "hrvo/dds/writer.h"
