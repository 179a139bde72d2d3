// SPDX-License-Identifier: Apache-2.0
#pragma once

// A Fast DDS content filter that keeps only the samples of a set of ids: ReaderOptions::only_ids.
// It reads the sample's first member, the int32 key of RobotState, WheelCommand, Goal,
// RobotTelemetry and CameraFrame, straight from the serialized bytes. Fast DDS evaluates a
// reader's filter before the sample takes a slot in the reader's history, so a flood of strange
// ids cannot use up the instances the lab's own robots need (max_instances in the profiles).

#include <fastdds/dds/topic/IContentFilterFactory.hpp>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace hrvo::dds::detail {

/// The filter class name registered with each participant that uses one.
inline constexpr const char* kIdFilterClass = "HRVO_ID_SET";

/// Which ids a filter keeps: those listed, or all but those listed.
struct IdSet {
  std::vector<std::int32_t> ids;  ///< sorted, no repeats
  bool except = false;            ///< true: every id but these
  bool operator==(const IdSet&) const = default;
};

/// The filter expression: "1,2,7" (these ids) or "!1,2,7" (all but these), sorted, no repeats.
std::string idFilterExpression(std::vector<std::int32_t> ids, bool except = false);

/// The set of an expression made by idFilterExpression; nothing if it is not one.
std::optional<IdSet> parseIdFilterExpression(const std::string& expression);

/// Whether a serialized sample (CDR encapsulation header, then the first member: an int32)
/// passes `set`. Too short, or an encapsulation other than plain CDR in either byte order:
/// dropped.
bool idFilterKeeps(const IdSet& set, const unsigned char* payload, std::size_t length);

// Fast DDS's filter interfaces have no virtual destructor; it never deletes through them (the
// factory deletes its own filters, as their own type).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wnon-virtual-dtor"
/// Makes and deletes the filters of kIdFilterClass (one factory serves every reader).
class IdFilterFactory final : public eprosima::fastdds::dds::IContentFilterFactory {
 public:
  ReturnCode_t create_content_filter(const char* filter_class_name, const char* type_name,
                                     const eprosima::fastdds::dds::TopicDataType* data_type,
                                     const char* filter_expression,
                                     const ParameterSeq& filter_parameters,
                                     eprosima::fastdds::dds::IContentFilter*& filter_instance) override;
  ReturnCode_t delete_content_filter(const char* filter_class_name,
                                     eprosima::fastdds::dds::IContentFilter* filter_instance) override;
};
#pragma GCC diagnostic pop

}  // namespace hrvo::dds::detail
