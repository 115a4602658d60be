// The election's "addressed" content filter. Answers in an election (votes, pre-vote replies)
// matter to the candidate they answer alone, but on one topic every agent heard every answer:
// N - 1 answers to N - 1 readers per round, which at 50 agents on one machine was a storm that
// kept the swarm from ever electing a leader. A reader on the filtered topic gets every election
// message except answers to other candidates. Each writer evaluates the filter for each reader
// (Fast DDS writer-side filtering), so those answers are never sent to it.
#pragma once

#include <cstdint>

#include <fastdds/dds/topic/IContentFilter.hpp>
#include <fastdds/dds/topic/IContentFilterFactory.hpp>

namespace swarm::comms {

/// The filter class name every swarm participant registers.
inline constexpr const char* kAddressedFilterClass = "SWARM_ADDRESSED";
/// Its one expression: parameter %0 is the reader's agent id.
inline constexpr const char* kAddressedFilterExpression = "answers addressed to %0";

/// Pure: whether an election message of this kind and candidate passes a reader of `self`.
bool AddressedTo(std::uint32_t kind, std::uint16_t candidate_id, std::uint16_t self);

// Fast DDS's filter interfaces have no virtual destructor: instances are deleted only as
// their own class here.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wnon-virtual-dtor"
/// Creates the filters (on swarm::msg::ElectionMessage only).
class AddressedFilterFactory final : public eprosima::fastdds::dds::IContentFilterFactory {
 public:
  ReturnCode_t create_content_filter(const char* filter_class_name,
                                     const char* type_name,
                                     const eprosima::fastdds::dds::TopicDataType* data_type,
                                     const char* filter_expression,
                                     const ParameterSeq& filter_parameters,
                                     eprosima::fastdds::dds::IContentFilter*& filter) override;
  ReturnCode_t delete_content_filter(const char* filter_class_name,
                                     eprosima::fastdds::dds::IContentFilter* filter) override;
  static AddressedFilterFactory* Instance();
};
#pragma GCC diagnostic pop

}  // namespace swarm::comms
