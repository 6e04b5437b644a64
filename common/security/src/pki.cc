#include "crewsim/security/pki.h"

#include <openssl/bio.h>
#include <openssl/err.h>
#include <openssl/evp.h>
#include <openssl/pem.h>
#include <openssl/pkcs7.h>
#include <openssl/rand.h>
#include <openssl/x509.h>
#include <openssl/x509v3.h>

#include <ctime>
#include <memory>

#include "crewsim/util/check.h"

namespace crewsim::security {
namespace {

template <class T, void (*F)(T*)>
struct Deleter {
  void operator()(T* p) const { F(p); }
};
using Bio = std::unique_ptr<BIO, Deleter<BIO, BIO_free_all>>;
using Key = std::unique_ptr<EVP_PKEY, Deleter<EVP_PKEY, EVP_PKEY_free>>;
using Cert = std::unique_ptr<X509, Deleter<X509, X509_free>>;
using Pkcs7 = std::unique_ptr<PKCS7, Deleter<PKCS7, PKCS7_free>>;
using Store = std::unique_ptr<X509_STORE, Deleter<X509_STORE, X509_STORE_free>>;

// OpenSSL's last error as text, for the messages.
std::string SslError() {
  const unsigned long e = ERR_get_error();
  if (e == 0) return "no OpenSSL error queued";
  char buf[256];
  ERR_error_string_n(e, buf, sizeof buf);
  ERR_clear_error();
  return buf;
}

template <class T>
T* Must(T* p, const char* what) {
  CREWSIM_THROW_UNLESS(p != nullptr, "pki: ", what, " failed: ", SslError());
  return p;
}
void Must(int ok, const char* what) { CREWSIM_THROW_UNLESS(ok == 1, "pki: ", what, " failed: ", SslError()); }

Bio MemBio(const std::string& text) {
  return Bio(Must(BIO_new_mem_buf(text.data(), static_cast<int>(text.size())), "BIO_new_mem_buf"));
}
std::string BioText(BIO* b) {
  char* data = nullptr;
  const long n = BIO_get_mem_data(b, &data);
  return std::string(data, static_cast<std::size_t>(n));
}

Key ReadKey(const std::string& pem) {
  Bio b = MemBio(pem);
  return Key(Must(PEM_read_bio_PrivateKey(b.get(), nullptr, nullptr, nullptr), "reading a private key"));
}
Cert ReadCert(const std::string& pem) {
  Bio b = MemBio(pem);
  return Cert(Must(PEM_read_bio_X509(b.get(), nullptr, nullptr, nullptr), "reading a certificate"));
}

void AddExtension(X509* cert, X509* issuer, int nid, const char* value) {
  X509V3_CTX ctx;
  X509V3_set_ctx_nodb(&ctx);
  X509V3_set_ctx(&ctx, issuer, cert, nullptr, nullptr, 0);
  X509_EXTENSION* ext = Must(X509V3_EXT_conf_nid(nullptr, &ctx, nid, value), "X509V3_EXT_conf_nid");
  const int ok = X509_add_ext(cert, ext, -1);
  X509_EXTENSION_free(ext);
  Must(ok, "X509_add_ext");
}

// A new certificate "CN=<cn>" for `key`, issued by `issuer` (nullptr: self-signed) and
// signed with `issuer_key` (ECDSA with SHA-256).
Cert NewCert(const std::string& cn, EVP_PKEY* key, X509* issuer, EVP_PKEY* issuer_key, bool ca, const Validity& v) {
  Cert c(Must(X509_new(), "X509_new"));
  Must(X509_set_version(c.get(), 2), "X509_set_version");
  unsigned char serial[16];
  Must(RAND_bytes(serial, sizeof serial), "RAND_bytes");
  serial[0] &= 0x7f;  // positive
  BIGNUM* bn = Must(BN_bin2bn(serial, sizeof serial, nullptr), "BN_bin2bn");
  Must(BN_to_ASN1_INTEGER(bn, X509_get_serialNumber(c.get())) != nullptr ? 1 : 0, "BN_to_ASN1_INTEGER");
  BN_free(bn);
  X509_NAME* name = X509_get_subject_name(c.get());
  Must(X509_NAME_add_entry_by_txt(name, "CN", MBSTRING_UTF8, reinterpret_cast<const unsigned char*>(cn.c_str()), -1,
                                  -1, 0),
       "X509_NAME_add_entry_by_txt");
  Must(X509_set_issuer_name(c.get(), issuer != nullptr ? X509_get_subject_name(issuer) : name), "set issuer");
  Must(ASN1_TIME_set(X509_getm_notBefore(c.get()), static_cast<std::time_t>(v.not_before_s)) != nullptr ? 1 : 0,
       "notBefore");
  Must(ASN1_TIME_set(X509_getm_notAfter(c.get()), static_cast<std::time_t>(v.not_after_s)) != nullptr ? 1 : 0,
       "notAfter");
  Must(X509_set_pubkey(c.get(), key), "X509_set_pubkey");
  X509* iss = issuer != nullptr ? issuer : c.get();
  AddExtension(c.get(), iss, NID_basic_constraints, ca ? "critical,CA:TRUE" : "critical,CA:FALSE");
  AddExtension(c.get(), iss, NID_key_usage, ca ? "critical,keyCertSign,cRLSign,digitalSignature" : "critical,digitalSignature,keyAgreement");
  AddExtension(c.get(), iss, NID_subject_key_identifier, "hash");
  Must(X509_sign(c.get(), issuer_key, EVP_sha256()) > 0 ? 1 : 0, "X509_sign");
  return c;
}

KeyPair ToPem(X509* cert, EVP_PKEY* key) {
  Bio cb(Must(BIO_new(BIO_s_mem()), "BIO_new"));
  Must(PEM_write_bio_X509(cb.get(), cert), "PEM_write_bio_X509");
  Bio kb(Must(BIO_new(BIO_s_mem()), "BIO_new"));
  Must(PEM_write_bio_PrivateKey(kb.get(), key, nullptr, nullptr, 0, nullptr, nullptr), "PEM_write_bio_PrivateKey");
  return {BioText(cb.get()), BioText(kb.get())};
}

Key NewEcKey() { return Key(Must(EVP_EC_gen("prime256v1"), "EVP_EC_gen(prime256v1)")); }

}  // namespace

void CertOptions::validate() const {
  util::RequireInRange("CertOptions", "days", days, 1, 3650);
  CREWSIM_THROW_UNLESS(enrolled_at_s >= 0, "CertOptions.enrolled_at_s: ", enrolled_at_s, " (s since 1970, 0 = now)");
}

Validity ValidityOf(const CertOptions& o) {
  o.validate();
  const std::int64_t at = o.enrolled_at_s != 0 ? o.enrolled_at_s : static_cast<std::int64_t>(std::time(nullptr));
  return {at - kSecondsPerDay, at + kSecondsPerDay * o.days};
}

std::int64_t NotAfterOf(const std::string& certificate_pem) {
  Cert c = ReadCert(certificate_pem);
  std::tm t{};
  Must(ASN1_TIME_to_tm(X509_get0_notAfter(c.get()), &t), "ASN1_TIME_to_tm");
  return static_cast<std::int64_t>(::timegm(&t));
}

KeyPair MakeCertificateAuthority(const std::string& common_name, const CertOptions& options) {
  options.validate();
  CREWSIM_THROW_UNLESS(!common_name.empty(), "pki: the CA's common name is empty");
  Key key = NewEcKey();
  Cert cert = NewCert(common_name, key.get(), nullptr, key.get(), true, ValidityOf(options));
  return ToPem(cert.get(), key.get());
}

KeyPair MakeIdentity(const KeyPair& ca, const std::string& common_name, const CertOptions& options) {
  options.validate();
  CREWSIM_THROW_UNLESS(!common_name.empty(), "pki: an identity's common name is empty");
  Cert ca_cert = ReadCert(ca.certificate_pem);
  Key ca_key = ReadKey(ca.private_key_pem);
  Key key = NewEcKey();
  Cert cert = NewCert(common_name, key.get(), ca_cert.get(), ca_key.get(), false, ValidityOf(options));
  return ToPem(cert.get(), key.get());
}

std::string SignSmime(const KeyPair& signer, const std::string& document) {
  Cert cert = ReadCert(signer.certificate_pem);
  Key key = ReadKey(signer.private_key_pem);
  const int flags = PKCS7_DETACHED | PKCS7_TEXT | PKCS7_STREAM;
  Bio in = MemBio(document);
  Pkcs7 p7(Must(PKCS7_sign(cert.get(), key.get(), nullptr, in.get(), flags), "PKCS7_sign"));
  Bio out(Must(BIO_new(BIO_s_mem()), "BIO_new"));
  Must(SMIME_write_PKCS7(out.get(), p7.get(), in.get(), flags), "SMIME_write_PKCS7");
  return BioText(out.get());
}

bool VerifySmime(const KeyPair& ca, const std::string& smime, std::string* content) {
  Bio in = MemBio(smime);
  BIO* data = nullptr;
  Pkcs7 p7(SMIME_read_PKCS7(in.get(), &data));
  Bio data_owner(data);
  if (!p7) {
    ERR_clear_error();
    return false;
  }
  Store store(Must(X509_STORE_new(), "X509_STORE_new"));
  Cert ca_cert = ReadCert(ca.certificate_pem);
  Must(X509_STORE_add_cert(store.get(), ca_cert.get()), "X509_STORE_add_cert");
  Bio out(Must(BIO_new(BIO_s_mem()), "BIO_new"));
  const bool ok = PKCS7_verify(p7.get(), nullptr, store.get(), data, out.get(), PKCS7_TEXT) == 1;
  ERR_clear_error();
  if (ok && content != nullptr) *content = BioText(out.get());
  return ok;
}

std::string SubjectOf(const std::string& certificate_pem) {
  Cert c = ReadCert(certificate_pem);
  Bio out(Must(BIO_new(BIO_s_mem()), "BIO_new"));
  Must(X509_NAME_print_ex(out.get(), X509_get_subject_name(c.get()), 0, XN_FLAG_RFC2253) >= 0 ? 1 : 0,
       "X509_NAME_print_ex");
  return BioText(out.get());
}

bool IsSignedBy(const std::string& certificate_pem, const KeyPair& ca) {
  Cert c = ReadCert(certificate_pem);
  Cert ca_cert = ReadCert(ca.certificate_pem);
  EVP_PKEY* pub = Must(X509_get0_pubkey(ca_cert.get()), "X509_get0_pubkey");
  const bool ok = X509_verify(c.get(), pub) == 1;
  ERR_clear_error();
  return ok;
}

}  // namespace crewsim::security
