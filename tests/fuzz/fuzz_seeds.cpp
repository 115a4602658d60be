// Writes the seed corpus of swarm_fuzz_samples: one valid serialized sample of each topic,
// prefixed by its topic byte, so the fuzzer starts from what the swarm really sends; and, given
// a second directory, that of swarm_fuzz_receive: each sample an agent receives as one frame
// ([topic][writer][length, 2 bytes LE][payload]), and all of them in one run.
#include <cstdint>
#include <fstream>
#include <iostream>
#include <string>

#include "swarm/comms/convert.hpp"
#include "swarm/comms/topics.hpp"

namespace {

using namespace swarm;
using namespace swarm::comms;

int written = 0;
std::string receive_dir;  // empty: no receive corpus
std::string receive_all;  // every frame, in order

// One receive frame: topics 0-6 are numbered alike in both harnesses.
std::string Frame(std::uint8_t topic, const eprosima::fastrtps::rtps::SerializedPayload_t& p) {
  std::string f;
  f.push_back(static_cast<char>(topic));
  f.push_back(static_cast<char>(topic + 1));  // a writer of its own
  f.push_back(static_cast<char>(p.length & 0xff));
  f.push_back(static_cast<char>((p.length >> 8) & 0xff));
  f.append(reinterpret_cast<const char*>(p.data), p.length);
  return f;
}

template <typename Topic>
void Write(const std::string& dir,
           std::uint8_t topic,
           const typename Topic::Core& core,
           const std::string& variant = "") {
  typename Topic::PubSub type;
  typename Topic::Idl idl = ToIdl(core);
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&idl)());
  if (!type.serialize(&idl, &payload)) {
    std::cerr << "cannot serialize a " << Topic::kName << " sample\n";
    std::exit(1);
  }
  std::ofstream out(dir + "/seed_" + std::to_string(topic) + variant, std::ios::binary);
  out.put(static_cast<char>(topic));
  out.write(reinterpret_cast<const char*>(payload.data), payload.length);
  ++written;
  if (!receive_dir.empty() && topic <= 6) {
    const std::string frame = Frame(topic, payload);
    std::ofstream(receive_dir + "/seed_" + std::to_string(topic) + variant, std::ios::binary)
        << frame;
    receive_all += frame;
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2 && argc != 3) {
    std::cerr << "usage: swarm_fuzz_seeds DIR [RECEIVE_DIR]\n";
    return 2;
  }
  const std::string dir = argv[1];
  if (argc == 3) receive_dir = argv[2];
  types::AgentState s;
  s.agent_id = 3;
  s.seq = 7;
  s.p_W = {10, 20, 50};
  s.battery_soc = 0.8;
  Write<topics::State>(dir, 0, s);
  types::ElectionMessage e;
  e.sender_id = 2;
  e.term = 4;
  e.candidate_id = 2;
  Write<topics::Election>(dir, 1, e);
  types::Allocation a;
  a.issuer_id = 1;
  a.term = 2;
  a.version = 3;
  types::AreaAssignment as;
  as.agent_id = 2;
  types::Region r;
  r.vertices_W = {{0, 0}, {10, 0}, {10, 10}, {0, 10}};
  as.regions.push_back(r);
  a.assignments.push_back(as);
  Write<topics::AllocationTopic>(dir, 2, a);
  types::CoverageState c;
  c.agent_id = 1;
  c.cols = 4;
  c.rows = 2;
  c.cell_size_m = 10;
  c.swept_bits = {0x0f};
  Write<topics::Coverage>(dir, 3, c);
  c.cols = 40;  // a window: bytes 3 and 4 of a 10-byte bitset
  c.first_byte = 3;
  c.swept_bits = {0xf0, 0x01};
  Write<topics::Coverage>(dir, 3, c, "_window");
  types::Detection d;
  d.detection_id = 99;
  d.reporter_id = 1;
  d.p_W = {5, 5, 0};
  d.confidence = 0.9;
  Write<topics::DetectionTopic>(dir, 4, d);
  types::DetectionAck k;
  k.detection_id = 99;
  Write<topics::DetectionAckTopic>(dir, 5, k);
  types::RescueTask t;
  t.task_id = 1;
  t.rescuer_id = 4;
  t.radius_m = 50;
  t.detection_ids = {99};
  Write<topics::Rescue>(dir, 6, t);
  types::MissionCommand m;
  m.command_id = 5;
  m.target_id = 0;
  Write<topics::Command>(dir, 7, m);
  types::CommandAck ca;
  ca.command_id = 5;
  ca.agent_id = 2;
  ca.accepted = true;
  Write<topics::CommandAckTopic>(dir, 8, ca);
  types::FaultCommand f;
  f.fault_id = 6;
  f.target_id = 2;
  f.duration_s = 10;
  Write<topics::Fault>(dir, 9, f);
  types::Event ev;
  ev.source_id = 2;
  ev.code = "leader";
  ev.text = "agent 2 leads term 4";
  Write<topics::EventTopic>(dir, 10, ev);
  if (!receive_dir.empty()) {
    std::ofstream(receive_dir + "/seed_all", std::ios::binary) << receive_all;
  }
  std::cout << written << " seeds in " << dir << "\n";
  return 0;
}
