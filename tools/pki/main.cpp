// swarm_pki: the swarm's public-key infrastructure for DDS-Security. It makes a certificate
// authority, an identity (prime256v1 key and certificate) per agent, per ground station and for
// the tools, the signed governance document and each participant's signed permissions, with
// least privilege: only ground stations command, agents publish what agents publish, and fault
// injection is a separate grant, absent unless asked for. Keys are 0600 in a 0700 directory.
// Nothing already there is overwritten: a second `init` keeps the CA and every identity it
// finds; `rotate` retires one identity (moved to retired/<time>/) and issues a new one.
#include <sys/stat.h>
#include <unistd.h>

#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "swarm/app/process.hpp"
#include "swarm/comms/security.hpp"
#include "swarm/mission/scenario.hpp"

namespace {

namespace fs = std::filesystem;
using swarm::app::RunCommand;
namespace sec = swarm::comms::security;

constexpr const char* kOrg = "swarmsar";
constexpr const char* kCountry = "ES";

struct Pki {
  fs::path dir;
  int days = 365;
  bool faults = false;
  bool verbose = false;
};

bool Openssl(const std::vector<std::string>& args, std::string* error) {
  std::vector<std::string> argv = {"openssl"};
  argv.insert(argv.end(), args.begin(), args.end());
  std::string out;
  if (RunCommand(argv, &out) == 0) return true;
  std::string cmd;
  for (const auto& a : argv) cmd += (cmd.empty() ? "" : " ") + a;
  *error = "'" + cmd + "' failed: " + out;
  while (!error->empty() && error->back() == '\n') error->pop_back();
  return false;
}

bool Private(const fs::path& p, std::string* error) {
  if (chmod(p.c_str(), 0600) != 0) {
    *error = p.string() + ": cannot make it private (chmod 0600)";
    return false;
  }
  return true;
}

std::string Iso(std::time_t t) {
  char buf[32];
  std::strftime(buf, sizeof(buf), "%Y-%m-%dT%H:%M:%S", std::gmtime(&t));
  return buf;
}

bool MakeCa(const Pki& k, std::string* error) {
  const fs::path key = k.dir / "ca_key.pem", cert = k.dir / sec::kCaCert;
  if (fs::exists(key) && fs::exists(cert)) {
    std::cout << "  CA: kept " << cert.string() << "\n";
    return true;
  }
  if (fs::exists(key) || fs::exists(cert)) {
    *error = k.dir.string() + ": holds half a CA (ca_key.pem or ca_cert.pem alone); nothing done";
    return false;
  }
  if (!Openssl({"ecparam", "-name", "prime256v1", "-genkey", "-noout", "-out", key}, error) ||
      !Private(key, error) ||
      !Openssl({"req", "-new", "-x509", "-sha256", "-key", key, "-out", cert, "-days",
                std::to_string(k.days), "-subj",
                std::string("/C=") + kCountry + "/O=" + kOrg + "/CN=" + kOrg + " CA"},
               error)) {
    return false;
  }
  std::cout << "  CA: made " << cert.string() << " (key " << key.string() << ", 0600)\n";
  return true;
}

bool MakeIdentity(const Pki& k, const std::string& name, std::string* error) {
  const fs::path key = k.dir / sec::KeyFile(name), cert = k.dir / sec::CertFile(name);
  if (fs::exists(key) && fs::exists(cert)) {
    if (k.verbose) std::cout << "  " << name << ": kept\n";
    return true;
  }
  const fs::path csr = k.dir / (name + ".csr");
  const bool ok =
      Openssl({"ecparam", "-name", "prime256v1", "-genkey", "-noout", "-out", key}, error) &&
      Private(key, error) &&
      Openssl({"req", "-new", "-sha256", "-key", key, "-out", csr, "-subj",
               std::string("/C=") + kCountry + "/O=" + kOrg + "/CN=" + name},
              error) &&
      Openssl(
          {"x509", "-req", "-sha256", "-in", csr, "-CA", k.dir / sec::kCaCert, "-CAkey",
           k.dir / "ca_key.pem", "-CAcreateserial", "-out", cert, "-days", std::to_string(k.days)},
          error);
  std::error_code ec;
  fs::remove(csr, ec);
  if (ok) std::cout << "  " << name << ": identity made\n";
  return ok;
}

bool Sign(const Pki& k, const fs::path& xml, const fs::path& smime, std::string* error) {
  return Openssl({"smime", "-sign", "-in", xml, "-text", "-out", smime, "-signer",
                  k.dir / sec::kCaCert, "-inkey", k.dir / "ca_key.pem"},
                 error);
}

std::string DomainRange() {
  return "<domains><id_range><min>0</min><max>" + std::to_string(swarm::comms::kMaxDomain) +
         "</max></id_range></domains>";
}

bool WriteGovernance(const Pki& k, std::string* error) {
  const fs::path xml = k.dir / "governance.xml";
  std::ofstream(xml) << R"(<?xml version="1.0" encoding="UTF-8"?>
<!-- swarmsar governance: only authenticated participants join; discovery, liveliness and every
     topic's data and metadata are encrypted; reads and writes are access-controlled. -->
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      )" << DomainRange()
                     << R"(
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>NONE</rtps_protection_kind>
      <topic_access_rules>
        <topic_rule>
          <topic_expression>*</topic_expression>
          <enable_discovery_protection>true</enable_discovery_protection>
          <enable_liveliness_protection>true</enable_liveliness_protection>
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <metadata_protection_kind>ENCRYPT</metadata_protection_kind>
          <data_protection_kind>ENCRYPT</data_protection_kind>
        </topic_rule>
      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
)";
  return Sign(k, xml, k.dir / sec::kGovernance, error);
}

std::string Topics(const std::vector<std::string>& names) {
  std::string s = "<topics>";
  for (const auto& n : names) s += "<topic>" + n + "</topic>";
  return s + "</topics>";
}

bool WritePermissions(const Pki& k, const std::string& name, std::string* error) {
  const sec::Grant g = sec::GrantFor(name, k.faults);
  const std::time_t now = std::time(nullptr);
  const fs::path xml = k.dir / ("permissions_" + name + ".xml");
  std::ofstream out(xml);
  out << R"(<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">
  <permissions>
    <grant name=")"
      << name << R"(">
      <subject_name>CN=)"
      << name << ",O=" << kOrg << ",C=" << kCountry << R"(</subject_name>
      <validity><not_before>)"
      << Iso(now - 86400) << "</not_before><not_after>"
      << Iso(now + static_cast<std::time_t>(k.days) * 86400) << R"(</not_after></validity>
      <allow_rule>
        )"
      << DomainRange();
  if (!g.publish.empty()) out << "\n        <publish>" << Topics(g.publish) << "</publish>";
  if (!g.subscribe.empty()) out << "\n        <subscribe>" << Topics(g.subscribe) << "</subscribe>";
  out << R"(
      </allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
)";
  out.close();
  return Sign(k, xml, k.dir / sec::PermissionsFile(name), error);
}

std::vector<std::string> Names(const std::vector<int>& agents, int ground_stations) {
  std::vector<std::string> names;
  for (int id : agents) names.push_back(sec::IdentityFor(id));
  names.push_back(sec::kGroundStationIdentity);
  for (int g = 2; g <= ground_stations; ++g)
    names.push_back(sec::kGroundStationIdentity + std::to_string(g));
  names.push_back(sec::kToolsIdentity);
  return names;
}

// Every identity of the directory: each <name>_cert.pem but the CA's.
std::vector<std::string> Existing(const fs::path& dir) {
  std::set<std::string> names;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string f = e.path().filename().string();
    const std::string tail = "_cert.pem";
    if (f.size() > tail.size() && f.compare(f.size() - tail.size(), tail.size(), tail) == 0 &&
        f != sec::kCaCert) {
      names.insert(f.substr(0, f.size() - tail.size()));
    }
  }
  return {names.begin(), names.end()};
}

bool PrepareDir(const fs::path& dir, std::string* error) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || chmod(dir.c_str(), 0700) != 0) {
    *error = dir.string() + ": cannot create it as a private (0700) directory";
    return false;
  }
  return true;
}

// init: the CA (if absent), every identity (if absent), their permissions and the governance.
int Init(Pki k,
         const std::string& dir,
         const std::string& scenario_path,
         std::vector<int> agents,
         int ground_stations) {
  std::string error;
  if (!scenario_path.empty()) {
    swarm::mission::Scenario scenario;
    if (!swarm::app::LoadScenarioOrReport(scenario_path, &scenario)) {
      return swarm::app::kExitUsage;
    }
    for (const auto& a : scenario.agents) agents.push_back(a.id);
  }
  if (agents.empty()) {
    std::cerr << "init: give --scenario or --agents\n";
    return swarm::app::kExitUsage;
  }
  std::cout << "swarm PKI in " << dir << (k.faults ? " (fault injection granted)" : "") << "\n";
  if (!PrepareDir(k.dir, &error) || !MakeCa(k, &error)) {
    std::cerr << error << "\n";
    return swarm::app::kExitFailure;
  }
  const auto names = Names(agents, ground_stations);
  for (const auto& name : names) {
    if (!MakeIdentity(k, name, &error) || !WritePermissions(k, name, &error)) {
      std::cerr << error << "\n";
      return swarm::app::kExitFailure;
    }
  }
  if (!WriteGovernance(k, &error)) {
    std::cerr << error << "\n";
    return swarm::app::kExitFailure;
  }
  std::cout << "  " << names.size() << " identities with signed permissions; governance signed\n"
            << "use: --security " << dir << " (or comms: {security: " << dir
            << "} in the scenario)\n";
  return swarm::app::kExitOk;
}

// rotate: one identity retired (to retired/<time>/) and issued a new key and certificate.
int Rotate(Pki k, const std::string& rotate_name) {
  std::string error;
  if (!fs::exists(k.dir / sec::CertFile(rotate_name))) {
    std::cerr << (k.dir / sec::CertFile(rotate_name)).string() << ": no such identity\n";
    return swarm::app::kExitUsage;
  }
  char stamp[32];
  const std::time_t now = std::time(nullptr);
  std::strftime(stamp, sizeof(stamp), "%Y%m%d-%H%M%S", std::gmtime(&now));
  const fs::path retired = k.dir / "retired" / stamp;
  std::error_code ec;
  fs::create_directories(retired, ec);
  for (const auto& f : {sec::KeyFile(rotate_name), sec::CertFile(rotate_name)}) {
    fs::rename(k.dir / f, retired / f, ec);
    if (ec) {
      std::cerr << (k.dir / f).string() << ": cannot retire it: " << ec.message() << "\n";
      return swarm::app::kExitFailure;
    }
  }
  // The grant keeps the fault permission it had.
  std::ifstream perms(k.dir / ("permissions_" + rotate_name + ".xml"));
  const std::string text((std::istreambuf_iterator<char>(perms)), std::istreambuf_iterator<char>());
  k.faults = text.find("swarm/fault") != std::string::npos;
  if (!MakeIdentity(k, rotate_name, &error) || !WritePermissions(k, rotate_name, &error)) {
    std::cerr << error << "\n";
    return swarm::app::kExitFailure;
  }
  std::cout << rotate_name << ": rotated; the old key and certificate are in " << retired.string()
            << "\nrestart that participant with the new files; peers need nothing new (same CA)\n";
  return swarm::app::kExitOk;
}

// check: every identity verified against the CA, its key private, its permissions signed.
int Check(const Pki& k, const std::string& dir) {
  int bad = 0;
  const auto names = Existing(k.dir);
  if (names.empty()) {
    std::cerr << dir << ": no identities\n";
    return swarm::app::kExitUsage;
  }
  for (const auto& name : names) {
    std::string out;
    const int rc = RunCommand({"openssl", "verify", "-CAfile", (k.dir / sec::kCaCert).string(),
                               (k.dir / sec::CertFile(name)).string()},
                              &out);
    struct stat st {};
    const bool key_private =
        stat((k.dir / sec::KeyFile(name)).c_str(), &st) == 0 && (st.st_mode & 077) == 0;
    const bool perms = fs::exists(k.dir / sec::PermissionsFile(name));
    const bool ok = rc == 0 && key_private && perms;
    bad += !ok;
    std::cout << "  " << name << ": " << (ok ? "ok" : "BAD")
              << (rc != 0 ? " (certificate does not verify against the CA)" : "")
              << (!key_private ? " (key missing or readable by others)" : "")
              << (!perms ? " (no signed permissions)" : "") << "\n";
  }
  if (!fs::exists(k.dir / sec::kGovernance)) {
    std::cout << "  governance: missing\n";
    ++bad;
  }
  return bad == 0 ? swarm::app::kExitOk : swarm::app::kExitFailure;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App cli{"swarm_pki: certificates, governance and permissions for a DDS-Security swarm"};
  cli.require_subcommand(1);
  Pki k;
  std::string dir, scenario_path;
  std::vector<int> agents;
  int ground_stations = 1;

  CLI::App* init = cli.add_subcommand(
      "init", "make the CA (if absent), every identity (if absent), governance and permissions");
  init->add_option("--dir", dir, "where the files go (made 0700)")->required();
  auto* sc = init->add_option("--scenario", scenario_path, "an identity for each of its agents");
  init->add_option("--agents", agents, "agent ids (instead of --scenario)")
      ->excludes(sc)
      ->check(CLI::Range(1, swarm::comms::kMaxAgentId));
  init->add_option("--ground-stations", ground_stations, "ground-station identities: gs, gs2...")
      ->check(CLI::Range(1, 9));
  init->add_option("--days", k.days, "validity of new certificates and permissions")
      ->check(CLI::Range(1, 3650));
  init->add_flag("--allow-faults", k.faults,
                 "grant fault injection: tools and ground stations publish swarm/fault, agents "
                 "read it (absent by default)");
  init->add_flag("--verbose", k.verbose, "name every identity kept");

  std::string rotate_name;
  CLI::App* rotate = cli.add_subcommand(
      "rotate",
      "retire one identity (moved to retired/<time>/) and issue a new key and certificate");
  rotate->add_option("--dir", dir, "the PKI directory")->required();
  rotate->add_option("--name", rotate_name, "identity: agentN, gs, gsN or tools")->required();
  rotate->add_option("--days", k.days, "validity of the new certificate")
      ->check(CLI::Range(1, 3650));

  CLI::App* check = cli.add_subcommand("check", "verify every identity against the CA");
  check->add_option("--dir", dir, "the PKI directory")->required();
  if (const auto rc = swarm::app::ParseCommandLine(&cli, argc, argv)) return *rc;
  k.dir = dir;
  if (RunCommand({"openssl", "version"}) != 0) {
    std::cerr << "swarm_pki: openssl not found (Debian: apt-get install openssl)\n";
    return swarm::app::kExitFailure;
  }

  if (*init) return Init(k, dir, scenario_path, agents, ground_stations);
  if (*rotate) return Rotate(k, rotate_name);
  return Check(k, dir);
}
