#include "crewsim/security/pki_directory.h"

#include <sys/stat.h>

#include <ctime>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "crewsim/security/documents.h"
#include "crewsim/util/check.h"

namespace crewsim::security {
namespace fs = std::filesystem;
namespace {

void WriteFile(const fs::path& path, const std::string& text, bool secret = false) {
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    CREWSIM_THROW_UNLESS(out.good(), "pki: cannot write ", path.string());
    out << text;
    CREWSIM_THROW_UNLESS(out.good(), "pki: writing ", path.string(), " failed");
  }
  if (secret) fs::permissions(path, fs::perms::owner_read | fs::perms::owner_write, fs::perm_options::replace);
}

std::string ReadFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  CREWSIM_THROW_UNLESS(in.good(), "pki: cannot read ", path.string(), " (made by crewsim pki init)");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

KeyPair ReadCa(const std::string& dir) {
  return {ReadFile(fs::path(dir) / "ca.pem"), ReadFile(fs::path(dir) / "ca.key.pem")};
}

void CheckIdentityName(const std::string& name) {
  CREWSIM_THROW_UNLESS(!name.empty() && name.find_first_of("/\\ ,=+<>#;\"") == std::string::npos &&
                           name != "." && name != "..",
                       "pki: identity name '", name, "' must be a plain word (no / , = + < > # ; or space)");
}

// `o` with its enrolment time fixed (now if 0): a certificate and its grant, or a CA and
// its identities, then end at the same second.
CertOptions Pinned(CertOptions o) {
  if (o.enrolled_at_s == 0) o.enrolled_at_s = static_cast<std::int64_t>(std::time(nullptr));
  return o;
}

}  // namespace

void PkiInitOptions::validate() const {
  CREWSIM_THROW_UNLESS(!dir.empty(), "PkiInitOptions.dir: required");
  certificates.validate();
}

void EnrollIdentity(const std::string& dir, const Identity& identity, const CertOptions& certificates) {
  CheckIdentityName(identity.name);
  const KeyPair ca = ReadCa(dir);
  const fs::path d = fs::path(dir) / identity.name;
  fs::create_directories(d);
  const CertOptions at = Pinned(certificates);
  const KeyPair id = MakeIdentity(ca, identity.name, at);
  WriteFile(d / "cert.pem", id.certificate_pem);
  WriteFile(d / "key.pem", id.private_key_pem, true);
  const Validity v = ValidityOf(at);
  Grant g{identity.name, SubjectOf(id.certificate_pem), identity.publish, identity.subscribe,
          XsDateTime(v.not_before_s), XsDateTime(v.not_after_s)};
  const std::string xml = PermissionsXml(g);
  WriteFile(d / "permissions.xml", xml);
  WriteFile(d / "permissions.p7s", SignSmime(ca, xml));
}

std::vector<std::string> InitPkiDirectory(const race::SessionFile& s, const PkiInitOptions& o) {
  o.validate();
  const fs::path dir(o.dir);
  CREWSIM_THROW_UNLESS(o.force || !fs::exists(dir / "ca.pem"), "pki: ", (dir / "ca.pem").string(),
                       " exists (a PKI is there already; --force replaces it and every identity)");
  fs::create_directories(dir);
  const CertOptions validity = Pinned(o.certificates);
  const KeyPair ca = MakeCertificateAuthority("crewsim session CA " + s.name, validity);
  WriteFile(dir / "ca.pem", ca.certificate_pem);
  WriteFile(dir / "ca.key.pem", ca.private_key_pem, true);
  const std::string gov = GovernanceXml();
  WriteFile(dir / "governance.xml", gov);
  WriteFile(dir / "governance.p7s", SignSmime(ca, gov));
  std::vector<std::string> names;
  std::ostringstream manifest;
  manifest << "# crewsim pki init: the identities of session " << s.name << "\nsession: " << s.name
           << "\nidentities:\n";
  for (const Identity& id : SessionIdentities(s)) {
    EnrollIdentity(o.dir, id, validity);
    names.push_back(id.name);
    manifest << "  - " << id.name << "\n";
  }
  WriteFile(dir / "pki.yaml", manifest.str());
  return names;
}

FirstExpiry FirstToExpire(const std::string& dir, const std::vector<std::string>& identities) {
  FirstExpiry first{"ca.pem", NotAfterOf(ReadFile(fs::path(dir) / "ca.pem"))};
  for (const auto& name : identities) {
    CheckIdentityName(name);
    const std::int64_t t = NotAfterOf(ReadFile(fs::path(dir) / name / "cert.pem"));
    if (t < first.not_after_s) first = {name, t};
  }
  return first;
}

std::string ExpiryNotice(const std::string& dir, const FirstExpiry& e, std::int64_t now_s, int within_days,
                         bool* expired) {
  const double left_days = static_cast<double>(e.not_after_s - now_s) / static_cast<double>(kSecondsPerDay);
  *expired = left_days < 0.0;
  if (left_days > within_days) return {};
  std::ostringstream m;
  m.setf(std::ios::fixed);
  m.precision(1);
  m << "PKI " << dir << ": the certificate of " << e.what;
  if (*expired) m << " expired " << -left_days << " days ago";
  else m << " expires in " << left_days << " days";
  m << " (" << XsDateTime(e.not_after_s) << " UTC)"
    << "; renew: crewsim pki init " << dir << " --session FILE --force [--days N], then hand every PC its files";
  return m.str();
}

transport::SecurityFiles SecurityFilesFor(const std::string& dir, const std::string& name) {
  CheckIdentityName(name);
  const fs::path d = fs::path(dir) / name;
  CREWSIM_THROW_UNLESS(fs::is_directory(d), "pki: no identity '", name, "' in ", dir,
                       " (crewsim pki init made the identities listed in ", (fs::path(dir) / "pki.yaml").string(), ")");
  transport::SecurityFiles f = transport::SecurityFiles::InPkiDirectory(dir, name);
  f.validate();
  return f;
}

}  // namespace crewsim::security
