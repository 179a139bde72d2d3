// SPDX-License-Identifier: Apache-2.0
#include "id_filter.h"

#include <algorithm>
#include <charconv>
#include <cstring>
#include <functional>

namespace hrvo::dds::detail {
namespace {

namespace fdds = eprosima::fastdds::dds;
using ReturnCode_t = eprosima::fastrtps::types::ReturnCode_t;

// RTPS encapsulation identifiers (first two bytes of a serialized payload, big-endian).
constexpr unsigned char kCdrBigEndian[2] = {0x00, 0x00};
constexpr unsigned char kCdrLittleEndian[2] = {0x00, 0x01};
constexpr std::size_t kEncapsulationBytes = 4;  // identifier and options

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wnon-virtual-dtor"  // see IdFilterFactory
class IdFilter final : public fdds::IContentFilter {
 public:
  explicit IdFilter(IdSet set) : set_(std::move(set)) {}
  [[nodiscard]] bool evaluate(const SerializedPayload& payload, const FilterSampleInfo& /*info*/,
                              const GUID_t& /*reader*/) const override {
    return idFilterKeeps(set_, payload.data, payload.length);
  }

 private:
  IdSet set_;
};
#pragma GCC diagnostic pop

}  // namespace

std::string idFilterExpression(std::vector<std::int32_t> ids, bool except) {
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  std::string expression = except ? "!" : "";
  for (std::size_t i = 0; i < ids.size(); ++i) {
    if (i > 0) expression += ',';
    expression += std::to_string(ids[i]);
  }
  return expression;
}

std::optional<IdSet> parseIdFilterExpression(const std::string& expression) {
  IdSet set;
  const char* at = expression.data();
  const char* const end = at + expression.size();
  if (at < end && *at == '!') {
    set.except = true;
    ++at;
  }
  while (at < end) {
    std::int32_t id = 0;
    const auto [next, error] = std::from_chars(at, end, id);
    if (error != std::errc() || (next != end && *next != ',')) return std::nullopt;
    set.ids.push_back(id);
    if (next == end) break;
    at = next + 1;
    if (at == end) return std::nullopt;  // a trailing comma
  }
  if (set.ids.empty() || std::adjacent_find(set.ids.begin(), set.ids.end(), std::greater_equal<>()) !=
                             set.ids.end()) {
    return std::nullopt;  // none, or not strictly increasing
  }
  return set;
}

bool idFilterKeeps(const IdSet& set, const unsigned char* payload, std::size_t length) {
  if (payload == nullptr || length < kEncapsulationBytes + sizeof(std::int32_t)) return false;
  const bool little = std::memcmp(payload, kCdrLittleEndian, 2) == 0;
  if (!little && std::memcmp(payload, kCdrBigEndian, 2) != 0) return false;
  const unsigned char* b = payload + kEncapsulationBytes;
  const std::uint32_t bits =
      little ? (std::uint32_t{b[0]} | std::uint32_t{b[1]} << 8 | std::uint32_t{b[2]} << 16 |
                std::uint32_t{b[3]} << 24)
             : (std::uint32_t{b[3]} | std::uint32_t{b[2]} << 8 | std::uint32_t{b[1]} << 16 |
                std::uint32_t{b[0]} << 24);
  std::int32_t id = 0;
  std::memcpy(&id, &bits, sizeof id);
  return std::binary_search(set.ids.begin(), set.ids.end(), id) != set.except;
}

ReturnCode_t IdFilterFactory::create_content_filter(const char* /*filter_class_name*/,
                                                    const char* /*type_name*/,
                                                    const fdds::TopicDataType* /*data_type*/,
                                                    const char* filter_expression,
                                                    const ParameterSeq& /*filter_parameters*/,
                                                    fdds::IContentFilter*& filter_instance) {
  // Parameters alone never change (nullptr expression): the ids live in the expression.
  if (filter_expression == nullptr) {
    return filter_instance != nullptr ? ReturnCode_t::RETCODE_OK
                                      : ReturnCode_t::RETCODE_BAD_PARAMETER;
  }
  auto ids = parseIdFilterExpression(filter_expression);
  if (!ids) return ReturnCode_t::RETCODE_BAD_PARAMETER;
  delete static_cast<IdFilter*>(filter_instance);  // only this factory's filters come back here
  filter_instance = new IdFilter(std::move(*ids));
  return ReturnCode_t::RETCODE_OK;
}

ReturnCode_t IdFilterFactory::delete_content_filter(const char* /*filter_class_name*/,
                                                    fdds::IContentFilter* filter_instance) {
  delete static_cast<IdFilter*>(filter_instance);
  return ReturnCode_t::RETCODE_OK;
}

}  // namespace hrvo::dds::detail
