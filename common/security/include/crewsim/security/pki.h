// The public-key material of a secured session, made with OpenSSL's libcrypto: a session
// CA (EC prime256v1, self-signed), identity certificates it signs, and S/MIME signatures
// of the governance and permissions documents (what `openssl smime -sign -text` writes),
// as the DDS Security builtin plugins read them (OMG DDS Security 1.1, 9.3.1 and 9.4.1.3).
#pragma once

#include <cstdint>
#include <string>

namespace crewsim::security {

/// A certificate and its private key, both PEM text.
struct KeyPair {
  std::string certificate_pem;
  std::string private_key_pem;  ///< unencrypted PKCS#8
};

/// Validity of the certificates made here and of the permissions grants signed with them
/// (`crewsim pki init --days`): from one day before the enrolment (clock skew between rig
/// PCs) to `days` days after it.
struct CertOptions {
  /// [1, 3650]. Default 365: a club's season (spring regattas to the autumn head races and
  /// the winter indoor season) with one enrolment a year; docs/operations.md.
  int days = 365;
  /// The enrolment time, s since the Unix epoch (UTC); 0 = now. A time in the past makes
  /// material that has expired already (the tests' expired identities).
  std::int64_t enrolled_at_s = 0;
  void validate() const;
};

/// Seconds in a day of the validity periods (UTC days; no leap second in POSIX time).
inline constexpr std::int64_t kSecondsPerDay = 86400;

/// When what `options` makes is valid, s since the Unix epoch (UTC), both ends included.
struct Validity {
  std::int64_t not_before_s = 0;
  std::int64_t not_after_s = 0;
};
/// [enrolled_at - 1 day, enrolled_at + days days] (enrolled_at 0: the system clock now).
Validity ValidityOf(const CertOptions& options);

/// The notAfter of a PEM certificate, s since the Unix epoch (UTC).
std::int64_t NotAfterOf(const std::string& certificate_pem);

/// A self-signed CA certificate with subject "CN=<common_name>" (basicConstraints CA:TRUE,
/// keyUsage keyCertSign). Throws crewsim::Error with OpenSSL's reason on failure.
KeyPair MakeCertificateAuthority(const std::string& common_name, const CertOptions& options = {});

/// An identity certificate "CN=<common_name>" signed by `ca` (CA:FALSE, digitalSignature).
KeyPair MakeIdentity(const KeyPair& ca, const std::string& common_name, const CertOptions& options = {});

/// `document` signed by `signer` as a clear-text S/MIME message (detached PKCS#7
/// signature, text/plain part).
std::string SignSmime(const KeyPair& signer, const std::string& document);

/// True if `smime` is a signature of its content by `ca`'s certificate (which must be
/// the signer's certificate itself or its issuer); the signed content into `content`.
bool VerifySmime(const KeyPair& ca, const std::string& smime, std::string* content = nullptr);

/// "CN=..." of a PEM certificate's subject (RFC 2253 form).
std::string SubjectOf(const std::string& certificate_pem);

/// True if `certificate_pem` is signed by `ca`'s certificate.
bool IsSignedBy(const std::string& certificate_pem, const KeyPair& ca);

}  // namespace crewsim::security
