// Conversions between the generated IDL types and the core types, with validation.
//
// ToIdl never fails. FromIdl checks everything a hostile or corrupt sample could get wrong
// (enum values out of range, NaN where a value is required, ids of 0, sizes that disagree) and
// returns false with the reason, leaving *out unspecified.
#pragma once

#include <string>

#include <swarm/msg/swarm.h>

#include "swarm/types/messages.hpp"

namespace swarm::comms {

msg::AgentState ToIdl(const types::AgentState& in);
bool FromIdl(const msg::AgentState& in, types::AgentState* out, std::string* why);

msg::ElectionMessage ToIdl(const types::ElectionMessage& in);
bool FromIdl(const msg::ElectionMessage& in, types::ElectionMessage* out, std::string* why);

msg::Allocation ToIdl(const types::Allocation& in);
bool FromIdl(const msg::Allocation& in, types::Allocation* out, std::string* why);

msg::CoverageState ToIdl(const types::CoverageState& in);
bool FromIdl(const msg::CoverageState& in, types::CoverageState* out, std::string* why);

msg::Detection ToIdl(const types::Detection& in);
bool FromIdl(const msg::Detection& in, types::Detection* out, std::string* why);

msg::DetectionAck ToIdl(const types::DetectionAck& in);
bool FromIdl(const msg::DetectionAck& in, types::DetectionAck* out, std::string* why);

msg::RescueTask ToIdl(const types::RescueTask& in);
bool FromIdl(const msg::RescueTask& in, types::RescueTask* out, std::string* why);

msg::MissionCommand ToIdl(const types::MissionCommand& in);
bool FromIdl(const msg::MissionCommand& in, types::MissionCommand* out, std::string* why);

msg::CommandAck ToIdl(const types::CommandAck& in);
bool FromIdl(const msg::CommandAck& in, types::CommandAck* out, std::string* why);

msg::FaultCommand ToIdl(const types::FaultCommand& in);
bool FromIdl(const msg::FaultCommand& in, types::FaultCommand* out, std::string* why);

msg::Event ToIdl(const types::Event& in);
bool FromIdl(const msg::Event& in, types::Event* out, std::string* why);

}  // namespace swarm::comms
