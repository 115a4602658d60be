// Static endpoint discovery: every process of the swarm is built from one IDL and one topic
// list, so which endpoints a participant may have follows from its id alone. Participants
// still find one another (SPDP), but no endpoint announcements are exchanged: each one
// announces, in its participant data, which of the listed endpoints it has created, and its
// peers match them from the list (Fast DDS STATIC EDP).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "swarm/comms/qos.hpp"

namespace swarm::comms {

/// The participant name static discovery looks peers up by.
std::string StaticParticipantName(int participant_id);

/// The user id of a participant's writer (or reader) of the topic at `topic_index` in
/// topics::All: unique across the swarm, > 0.
std::uint16_t StaticUserId(int participant_id, int topic_index, bool reader);

/// The static discovery description of every endpoint the listed participants may have: a
/// writer and a reader of every topic each, with the QoS WriterQos and ReaderQos give.
std::string StaticEndpointXml(const std::vector<int>& participant_ids, const QosTiming& timing);

}  // namespace swarm::comms
