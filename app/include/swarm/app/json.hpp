// JSON forms of the core types, for run logs and summaries.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "swarm/ledger/verdict.hpp"
#include "swarm/types/messages.hpp"

namespace swarm::app {

nlohmann::json ToJson(const types::AgentState& v);
nlohmann::json ToJson(const types::ElectionMessage& v);
nlohmann::json ToJson(const types::Allocation& v);
nlohmann::json ToJson(const types::CoverageState& v);
nlohmann::json ToJson(const types::Detection& v);
nlohmann::json ToJson(const types::DetectionAck& v);
nlohmann::json ToJson(const types::RescueTask& v);
nlohmann::json ToJson(const types::MissionCommand& v);
nlohmann::json ToJson(const types::CommandAck& v);
nlohmann::json ToJson(const types::FaultCommand& v);
nlohmann::json ToJson(const types::Event& v);
/// {"outcome": ..., "reasons": [{"code", "text"}, ...]}
nlohmann::json ToJson(const ledger::Verdict& v);

/// NaN and infinities become null (JSON has no NaN).
nlohmann::json Number(double v);

/// The inverse of ToJson for what a replay needs (run logs are ours, but may be cut short or
/// edited): false, with *out unspecified, when a field is missing, mistyped or out of range.
/// FromJson(ToJson(x)) == x for each of these (tested).
bool FromJson(const nlohmann::json& j, types::AgentState* out);
bool FromJson(const nlohmann::json& j, types::CoverageState* out);
bool FromJson(const nlohmann::json& j, types::Detection* out);
bool FromJson(const nlohmann::json& j, types::RescueTask* out);
bool FromJson(const nlohmann::json& j, types::Event* out);
bool FromJson(const nlohmann::json& j, types::CommandAck* out);

/// Standard base64 (RFC 4648, with padding), for bitsets in run logs.
std::string Base64(const std::vector<std::uint8_t>& bytes);
/// A 64-bit digest as 16 hex digits (JSON readers that hold numbers as doubles keep it whole).
std::string DigestHex(std::uint64_t digest);
/// The inverse; false (and *out untouched) on a character or length base64 does not allow.
bool FromBase64(const std::string& text, std::vector<std::uint8_t>* out);

}  // namespace swarm::app
