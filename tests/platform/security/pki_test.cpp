// The team PKI: certificates chain to the right CA and expire, keys stay private, and the signed
// governance and permissions documents verify with OpenSSL's PKCS7_verify exactly as Fast DDS calls it.
#include <gtest/gtest.h>
#include <openssl/objects.h>
#include <openssl/pem.h>
#include <sys/stat.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "platform/dds/topics.h"
#include "platform/security/access_rules.h"
#include "platform/security/certificates.h"
#include "platform/security/pem_files.h"
#include "platform/security/security_files.h"
#include "platform/security/smime.h"
#include "platform/security/team_pki.h"
#include "platform/util/input_error.h"
#include "security_test_dir.h"

namespace naoloop::security {
namespace {

namespace fs = std::filesystem;

// The signed document as Fast DDS reads it: SMIME_read_PKCS7, then PKCS7_verify with PKCS7_TEXT
// against a store holding only the permissions CA.
std::optional<std::string> fast_dds_verify(const std::string& smime_file, const std::string& ca_file) {
  BioPtr in(BIO_new_file(smime_file.c_str(), "r"));
  BIO* indata = nullptr;
  Pkcs7Ptr p7(SMIME_read_PKCS7(in.get(), &indata));
  BioPtr indata_owner(indata);
  if (!p7 || indata == nullptr) return std::nullopt;
  X509Ptr ca = read_certificate(ca_file);
  StorePtr store(X509_STORE_new());
  X509_STORE_add_cert(store.get(), ca.get());
  BioPtr out(BIO_new(BIO_s_mem()));
  if (PKCS7_verify(p7.get(), nullptr, store.get(), indata, out.get(), PKCS7_TEXT) != 1) return std::nullopt;
  std::string text = bio_text(out.get());  // S/MIME text has CRLF line ends
  text.erase(std::remove(text.begin(), text.end(), '\r'), text.end());
  return text;
}

unsigned mode_of(const std::string& path) {
  struct stat st {};
  ::stat(path.c_str(), &st);
  return st.st_mode & 0777;
}

std::string expect_input_error(const SecurityFiles& files) {
  try {
    check_security_files(files);
  } catch (const util::InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "check_security_files accepted the files";
  return "";
}

TEST(TeamPki, IdentitiesChainToTheTeamsCaOnlyAndKeysArePrivate) {
  TestDir dir("chain");
  make_run_team(dir.str("team"), {"nao-7"}, "station-1");
  make_run_team(dir.str("other"), {"nao-7"}, "station-1");
  const TeamPaths team(dir.str("team"));
  const TeamPaths other(dir.str("other"));
  X509Ptr robot = read_certificate(team.certificate("nao-7"));
  X509Ptr team_ca = read_certificate(team.identity_ca());
  X509Ptr other_ca = read_certificate(other.identity_ca());
  EXPECT_EQ(chain_problem(robot.get(), team_ca.get()), std::nullopt);
  const auto foreign = chain_problem(robot.get(), other_ca.get());
  ASSERT_TRUE(foreign.has_value());
  EXPECT_NE(foreign->find("not issued by the CA"), std::string::npos) << *foreign;
  EXPECT_EQ(subject_rfc2253(robot.get()), "CN=nao-7,OU=robot,O=naoloop");
  EXPECT_EQ(OBJ_obj2nid(X509_get0_tbs_sigalg(robot.get())->algorithm), NID_ecdsa_with_SHA256);
  EXPECT_EQ(mode_of(team.private_key("nao-7")), 0600u);
  EXPECT_EQ(mode_of(team.identity_ca_key()), 0600u);
  EXPECT_EQ(mode_of(team.dir + "/private"), 0700u);
  KeyPtr key = read_private_key(team.private_key("nao-7"));
  EXPECT_EQ(X509_check_private_key(robot.get(), key.get()), 1);
  EXPECT_NO_THROW(check_security_files(team_security_files(team.dir, "nao-7")));
  EXPECT_NO_THROW(check_security_files(team_security_files(team.dir, "station-1")));
}

TEST(TeamPki, SignedDocumentsVerifyAsFastDdsReadsThemAndNotAgainstAnotherCa) {
  TestDir dir("smime");
  make_run_team(dir.str("team"), {"nao-7"}, "station-1");
  make_run_team(dir.str("other"), {}, "station-1");
  const TeamPaths team(dir.str("team"));
  const auto governance = fast_dds_verify(team.governance(), team.permissions_ca());
  ASSERT_TRUE(governance.has_value());
  EXPECT_EQ(*governance, read_text_file(team.governance_xml()));
  const auto permissions = fast_dds_verify(team.permissions("nao-7"), team.permissions_ca());
  ASSERT_TRUE(permissions.has_value());
  EXPECT_EQ(*permissions, read_text_file(team.permissions_xml("nao-7")));
  EXPECT_FALSE(fast_dds_verify(team.permissions("nao-7"), TeamPaths(dir.str("other")).permissions_ca()));
  EXPECT_FALSE(fast_dds_verify(team.permissions("nao-7"), team.identity_ca()));  // the other CA of the team
  // multipart/signed with a detached PKCS#7 signature, as `openssl smime -sign -text` writes it.
  const std::string smime = read_text_file(team.permissions("nao-7"));
  EXPECT_NE(smime.find("multipart/signed"), std::string::npos);
  EXPECT_NE(smime.find("application/x-pkcs7-signature"), std::string::npos);
  EXPECT_NE(smime.find("Content-Type: text/plain"), std::string::npos);

  // One changed character in the signed part: the signature no longer verifies.
  std::string tampered = smime;
  const auto at = tampered.find("<default>DENY</default>");
  ASSERT_NE(at, std::string::npos);
  tampered.replace(at, 23, "<default>ALLOW</default");
  write_text_file(dir.str("tampered.p7s"), tampered, 0644);
  EXPECT_FALSE(fast_dds_verify(dir.str("tampered.p7s"), team.permissions_ca()));
  SecurityFiles files = team_security_files(team.dir, "nao-7");
  files.permissions = dir.str("tampered.p7s");
  EXPECT_NE(expect_input_error(files).find("tampered.p7s: the signature does not verify"), std::string::npos);
}

TEST(TeamPki, TheCheckNamesTheFileAndTheReason) {
  TestDir dir("check");
  make_run_team(dir.str("team"), {"nao-7", "nao-8"}, "station-1");
  make_run_team(dir.str("other"), {"nao-7"}, "station-1");
  const TeamPaths team(dir.str("team"));
  const TeamPaths other(dir.str("other"));

  // Expired: the certificate's validity lies in the past.
  const std::time_t now = std::time(nullptr);
  add_identity(team.dir, "nao-old", Role::kRobot, {now - 10 * 86400, now - 86400});
  std::string message = expect_input_error(team_security_files(team.dir, "nao-old"));
  EXPECT_NE(message.find(team.certificate("nao-old") + ": certificate has expired"), std::string::npos)
      << message;
  // Not yet valid.
  add_identity(team.dir, "nao-new", Role::kRobot, {now + 86400, now + 10 * 86400});
  message = expect_input_error(team_security_files(team.dir, "nao-new"));
  EXPECT_NE(message.find("certificate is not yet valid"), std::string::npos) << message;

  SecurityFiles files = team_security_files(team.dir, "nao-7");
  SecurityFiles foreign = files;  // another team's certificate and key
  foreign.certificate = other.certificate("nao-7");
  foreign.private_key = other.private_key("nao-7");
  message = expect_input_error(foreign);
  EXPECT_NE(
      message.find(other.certificate("nao-7") + ": certificate signature failure: not issued by the CA"),
      std::string::npos)
      << message;

  SecurityFiles wrong_key = files;
  wrong_key.private_key = team.private_key("nao-8");
  EXPECT_NE(expect_input_error(wrong_key).find("is not the one of"), std::string::npos);

  SecurityFiles wrong_grant = files;  // nao-8's permissions, signed by the team, for nao-7's certificate
  wrong_grant.permissions = team.permissions("nao-8");
  message = expect_input_error(wrong_grant);
  EXPECT_NE(message.find("subject_name: grants 'CN=nao-8,OU=robot,O=naoloop'"), std::string::npos) << message;

  SecurityFiles foreign_governance = files;
  foreign_governance.governance = other.governance();
  message = expect_input_error(foreign_governance);
  EXPECT_NE(message.find(other.governance() + ": the signature does not verify"), std::string::npos)
      << message;

  ::chmod(team.private_key("nao-7").c_str(), 0644);
  message = expect_input_error(files);
  EXPECT_NE(message.find("readable by others (mode 0644)"), std::string::npos) << message;
  ::chmod(team.private_key("nao-7").c_str(), 0600);

  fs::remove(team.governance());
  message = expect_input_error(files);
  EXPECT_NE(message.find(team.governance() + ": no such file"), std::string::npos) << message;

  // Several identities and none named: the option is named.
  try {
    team_security_files(team.dir, "");
    ADD_FAILURE() << "no identity named, several present";
  } catch (const util::InputError& e) {
    EXPECT_EQ(e.source(), "--security-identity");
  }
}

TEST(AccessRules, EveryProjectTopicHasAProtectionAndRobotsCannotCommandOrSetOffsets) {
  for (const auto& topic : dds::topics::kAll) {
    const TopicProtection& p = protection_for(topic.name);
    EXPECT_NE(p.topic, "*") << topic.name << " falls to the catch-all rule";
    EXPECT_NE(p.data, Protection::kNone) << topic.name;
    EXPECT_NE(robot_access_for(topic.name), nullptr) << topic.name << " has no robot rule";
  }
  for (const char* topic : {"naoloop/calibration_offsets", "naoloop/calibration_command",
                            "naoloop/calibration_sample", "naoloop/push_command"}) {
    EXPECT_EQ(protection_for(topic).data, Protection::kEncrypt) << topic;
  }
  for (const char* topic : {"naoloop/calibration_offsets", "naoloop/calibration_command",
                            "naoloop/calibration_result", "naoloop/walk_request", "naoloop/push_command"}) {
    EXPECT_FALSE(robot_access_for(topic)->publish) << topic;
  }
  EXPECT_TRUE(robot_access_for("naoloop/calibration_offsets")->subscribe);
  EXPECT_TRUE(robot_access_for("naoloop/calibration_sample")->publish);
  EXPECT_FALSE(robot_access_for("naoloop/calibration_sample")->subscribe);
  // A topic no table names: protected by the catch-all, denied to robots.
  EXPECT_EQ(protection_for("other/topic").topic, "*");
  EXPECT_EQ(robot_access_for("naoloop/not_yet_named"), nullptr);

  const std::string governance = governance_xml();
  EXPECT_NE(governance.find("<allow_unauthenticated_participants>false"), std::string::npos);
  EXPECT_NE(governance.find("<discovery_protection_kind>SIGN"), std::string::npos);
  EXPECT_NE(governance.find("<liveliness_protection_kind>SIGN"), std::string::npos);
  const std::string robot = permissions_xml("nao-7", "CN=nao-7", Role::kRobot, validity_for_days(1));
  const auto deny = robot.find("<deny_rule>");
  const auto allow = robot.find("<allow_rule>");
  ASSERT_NE(deny, std::string::npos);
  ASSERT_LT(deny, allow);
  const std::string denied = robot.substr(deny, allow - deny);
  EXPECT_NE(denied.find("<topic>naoloop/calibration_offsets</topic>"), std::string::npos);
  EXPECT_EQ(robot.find("<topic>*</topic>"), std::string::npos);
  EXPECT_NE(permissions_xml("s", "CN=s", Role::kStation, validity_for_days(1)).find("<topic>*</topic>"),
            std::string::npos);
}

}  // namespace
}  // namespace naoloop::security
