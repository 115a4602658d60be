// The election's "addressed" content filter (see the header).
#include "swarm/comms/addressed_filter.hpp"

#include <cstring>
#include <string>

#include <swarm/msg/swarmPubSubTypes.h>

#include "swarm/comms/pubsub.hpp"

namespace swarm::comms {
namespace dds = eprosima::fastdds::dds;
using ReturnCode = eprosima::fastrtps::types::ReturnCode_t;

namespace {

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wnon-virtual-dtor"
class AddressedFilter final : public dds::IContentFilter {
 public:
  explicit AddressedFilter(std::uint16_t self) : self_(self) {}
  bool evaluate(const SerializedPayload& payload,
                const FilterSampleInfo&,
                const GUID_t&) const override {
    msg::ElectionMessage m;
    // A sample that does not decode passes: its reader counts and rejects it. This runs in
    // a Fast DDS thread (the writer's or the receiver's), so the type support is the guarded
    // one: a malformed payload makes Fast CDR throw, and nothing may escape from here.
    if (!type_.deserialize(const_cast<SerializedPayload*>(&payload), &m)) return true;
    return AddressedTo(static_cast<std::uint32_t>(m.kind()), m.candidate_id(), self_);
  }

 private:
  std::uint16_t self_;
  // Made once per filter, not per sample: writers evaluate every sample for every reader.
  mutable Guarded<msg::ElectionMessagePubSubType> type_;
};
#pragma GCC diagnostic pop

}  // namespace

bool AddressedTo(std::uint32_t kind, std::uint16_t candidate_id, std::uint16_t self) {
  const bool answer = kind == static_cast<std::uint32_t>(msg::ELECTION_VOTE) ||
                      kind == static_cast<std::uint32_t>(msg::ELECTION_PRE_VOTE_REPLY);
  return !answer || candidate_id == self;
}

ReturnCode AddressedFilterFactory::create_content_filter(const char* filter_class_name,
                                                         const char* type_name,
                                                         const dds::TopicDataType*,
                                                         const char* filter_expression,
                                                         const ParameterSeq& filter_parameters,
                                                         dds::IContentFilter*& filter) {
  if (std::strcmp(filter_class_name, kAddressedFilterClass) != 0 ||
      std::string(type_name) != msg::ElectionMessagePubSubType().getName() ||
      filter_expression == nullptr ||
      std::strcmp(filter_expression, kAddressedFilterExpression) != 0 ||
      filter_parameters.length() != 1 || filter_parameters[0] == nullptr) {
    return ReturnCode::RETCODE_BAD_PARAMETER;
  }
  unsigned long self = 0;
  try {
    std::size_t used = 0;
    self = std::stoul(filter_parameters[0], &used);
    if (filter_parameters[0][used] != '\0' || self == 0 || self > 0xFFFF) {
      return ReturnCode::RETCODE_BAD_PARAMETER;
    }
  } catch (const std::exception&) {
    return ReturnCode::RETCODE_BAD_PARAMETER;
  }
  // Fast DDS hands back the previous instance when only the parameters change.
  delete static_cast<AddressedFilter*>(filter);
  filter = new AddressedFilter(static_cast<std::uint16_t>(self));
  return ReturnCode::RETCODE_OK;
}

ReturnCode AddressedFilterFactory::delete_content_filter(const char* filter_class_name,
                                                         dds::IContentFilter* filter) {
  if (std::strcmp(filter_class_name, kAddressedFilterClass) != 0) {
    return ReturnCode::RETCODE_BAD_PARAMETER;
  }
  delete static_cast<AddressedFilter*>(filter);
  return ReturnCode::RETCODE_OK;
}

AddressedFilterFactory* AddressedFilterFactory::Instance() {
  static AddressedFilterFactory factory;
  return &factory;
}

}  // namespace swarm::comms
