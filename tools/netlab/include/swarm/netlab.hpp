// A laboratory network of hosts in Linux network namespaces: each host is a namespace with one
// veth interface (eth0, 10.213.0.N/24) on a bridge that lives in a namespace of its own. Nothing
// touches the machine's own interfaces or routes, and the namespaces go when the lab does.
// Faults are applied inside the hosts: partitions and loss with nftables, delay and duplication
// with netem where the kernel has it, and a host's link taken down and up.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "swarm/app/process.hpp"

namespace swarm::netlab {

class NetLab {
 public:
  struct Host {
    std::string name;     ///< as the caller named it
    std::string ns;       ///< the namespace's name
    std::string address;  ///< eth0's IPv4 address
  };

  /// Whether this process may build a lab: root, `ip` and `nft`. *why says what is missing.
  static bool Available(std::string* why);

  /// Builds the bridge and one host per name. Labs left behind by processes that died are
  /// removed first. @returns nullptr with *error set (and nothing left behind) on failure.
  static std::unique_ptr<NetLab> Create(const std::vector<std::string>& host_names,
                                        std::string* error);
  ~NetLab();  ///< removes every namespace of the lab
  NetLab(const NetLab&) = delete;
  NetLab& operator=(const NetLab&) = delete;

  const std::vector<Host>& hosts() const { return hosts_; }
  const Host* host(const std::string& name) const;
  /// The prefix that runs a program on that host: {"/usr/sbin/ip" (as found), "netns", "exec",
  /// ns}.
  std::vector<std::string> Exec(const std::string& host) const;
  /// Moves the calling thread (and the threads it starts later) onto that host. Call it before
  /// any thread is started, so the whole process lives there.
  bool Enter(const std::string& host, std::string* error) const;

  /// Cuts the groups off from one another: a host of one group exchanges nothing with a host
  /// of another. Hosts in no group still reach everyone. Replaces any earlier partition.
  bool Partition(const std::vector<std::vector<std::string>>& groups, std::string* error);
  /// Removes the partition (loss, delay and links are left as they are).
  bool Heal(std::string* error);

  /// Packets each host receives are dropped at `loss` (0-1), duplicated at `duplicate` and
  /// delayed by `delay_ms`. Loss is nftables' (always there); duplication and delay need the
  /// kernel's netem. *applied says what took effect, e.g. "loss 0.05, delay and duplication
  /// not applied: no netem in this kernel".
  bool Impair(
      double loss, double duplicate, double delay_ms, std::string* applied, std::string* error);
  bool ClearImpairment(std::string* error);
  bool netem() const { return netem_; }

  /// Takes a host's link down or up (the host is cut off from every other, observers too).
  bool SetLink(const std::string& host, bool up, std::string* error);

 private:
  NetLab() = default;
  bool InHost(const Host& h, std::vector<std::string> argv, std::string* error) const;

  std::string prefix_;  ///< "swl-<pid>-"
  std::string bridge_ns_;
  std::vector<Host> hosts_;
  bool netem_ = false;
  bool impaired_ = false;
  bool partitioned_ = false;
};

}  // namespace swarm::netlab
