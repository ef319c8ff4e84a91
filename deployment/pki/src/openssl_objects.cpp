#include "openssl_objects.hpp"

#include <openssl/bio.h>
#include <openssl/ec.h>
#include <openssl/err.h>
#include <openssl/pem.h>
#include <openssl/pkcs7.h>
#include <openssl/sha.h>
#include <openssl/x509v3.h>
#include <sys/stat.h>

#include <cstdio>

#include "mvip/pki/pki.hpp"

namespace mvip::pki::ossl {

namespace {

struct BioFree { void operator()(BIO* b) const { BIO_free_all(b); } };
using Bio = std::unique_ptr<BIO, BioFree>;
struct NameFree { void operator()(X509_NAME* n) const { X509_NAME_free(n); } };
using Name = std::unique_ptr<X509_NAME, NameFree>;

[[noreturn]] void fail(const std::string& what) {
  char buffer[256] = {0};
  ERR_error_string_n(ERR_get_error(), buffer, sizeof buffer);
  ERR_clear_error();
  throw PkiError(what + ": " + buffer);
}

Name make_name(const std::vector<std::pair<std::string, std::string>>& subject) {
  Name name(X509_NAME_new());
  for (const auto& [field, value] : subject) {
    if (X509_NAME_add_entry_by_txt(name.get(), field.c_str(), MBSTRING_UTF8,
                                   reinterpret_cast<const unsigned char*>(value.c_str()), -1, -1, 0) != 1) {
      fail("subject field " + field + "=" + value);
    }
  }
  return name;
}

void add_extension(X509* cert, X509* issuer, int nid, const char* value) {
  X509V3_CTX ctx;
  X509V3_set_ctx_nodb(&ctx);
  X509V3_set_ctx(&ctx, issuer, cert, nullptr, nullptr, 0);
  X509_EXTENSION* ext = X509V3_EXT_conf_nid(nullptr, &ctx, nid, value);
  if (ext == nullptr) fail("certificate extension");
  X509_add_ext(cert, ext, -1);
  X509_EXTENSION_free(ext);
}

std::string bio_text(BIO* bio) {
  char* data = nullptr;
  const long size = BIO_get_mem_data(bio, &data);
  return std::string(data, static_cast<std::size_t>(size));
}

}  // namespace

Key make_key() {
  Key key(EVP_EC_gen("P-256"));
  if (!key) fail("EC P-256 key generation");
  return key;
}

Cert make_certificate(const CertRequest& r, EVP_PKEY* key, X509* issuer, EVP_PKEY* issuer_key) {
  Cert cert(X509_new());
  X509_set_version(cert.get(), 2);
  ASN1_INTEGER_set(X509_get_serialNumber(cert.get()), r.serial);
  // A minute back: a certificate made now is valid on a peer whose clock is a little behind.
  X509_gmtime_adj(X509_getm_notBefore(cert.get()), -60);
  X509_gmtime_adj(X509_getm_notAfter(cert.get()), static_cast<long>(r.valid_for.count()));
  const Name name = make_name(r.subject);
  X509_set_subject_name(cert.get(), name.get());
  X509_set_issuer_name(cert.get(), issuer ? X509_get_subject_name(issuer) : name.get());
  X509_set_pubkey(cert.get(), key);
  X509* signer = issuer ? issuer : cert.get();
  if (r.ca) {
    add_extension(cert.get(), signer, NID_basic_constraints, "critical,CA:TRUE");
    add_extension(cert.get(), signer, NID_key_usage, "critical,keyCertSign,cRLSign,digitalSignature");
  } else {
    add_extension(cert.get(), signer, NID_basic_constraints, "critical,CA:FALSE");
    add_extension(cert.get(), signer, NID_key_usage, "critical,digitalSignature,keyAgreement");
  }
  if (X509_sign(cert.get(), issuer_key ? issuer_key : key, EVP_sha256()) == 0) fail("signing a certificate");
  return cert;
}

unsigned char subject_hash_byte(const std::vector<std::pair<std::string, std::string>>& subject) {
  const Name name = make_name(subject);
  unsigned char* der = nullptr;
  const int size = i2d_X509_NAME(name.get(), &der);
  if (size <= 0) fail("DER subject");
  unsigned char md[SHA256_DIGEST_LENGTH];
  SHA256(der, static_cast<std::size_t>(size), md);
  OPENSSL_free(der);
  return md[0];
}

std::string subject_rfc2253(X509* cert) {
  Bio out(BIO_new(BIO_s_mem()));
  X509_NAME_print_ex(out.get(), X509_get_subject_name(cert), 0, XN_FLAG_RFC2253 & ~ASN1_STRFLGS_ESC_MSB);
  return bio_text(out.get());
}

std::string common_name(X509* cert) {
  X509_NAME* name = X509_get_subject_name(cert);
  const int at = X509_NAME_get_index_by_NID(name, NID_commonName, -1);
  if (at < 0) return {};
  const ASN1_STRING* s = X509_NAME_ENTRY_get_data(X509_NAME_get_entry(name, at));
  return std::string(reinterpret_cast<const char*>(ASN1_STRING_get0_data(s)), ASN1_STRING_length(s));
}

std::chrono::system_clock::time_point not_after(X509* cert) {
  struct tm t {};
  ASN1_TIME_to_tm(X509_get0_notAfter(cert), &t);
  return std::chrono::system_clock::from_time_t(timegm(&t));
}

bool signed_by(X509* cert, X509* ca) { return X509_verify(cert, X509_get0_pubkey(ca)) == 1; }

std::string smime_sign(const std::string& text, X509* signer, EVP_PKEY* key) {
  const int flags = PKCS7_DETACHED | PKCS7_STREAM | PKCS7_TEXT;
  Bio in(BIO_new_mem_buf(text.data(), static_cast<int>(text.size())));
  PKCS7* p7 = PKCS7_sign(signer, key, nullptr, in.get(), flags);
  if (p7 == nullptr) fail("S/MIME signing");
  Bio out(BIO_new(BIO_s_mem()));
  Bio again(BIO_new_mem_buf(text.data(), static_cast<int>(text.size())));
  const int ok = SMIME_write_PKCS7(out.get(), p7, again.get(), flags);
  PKCS7_free(p7);
  if (ok != 1) fail("S/MIME writing");
  return bio_text(out.get());
}

void write_key(const std::string& path, EVP_PKEY* key) {
  const mode_t old = ::umask(077);
  Bio out(BIO_new_file(path.c_str(), "w"));
  ::umask(old);
  if (!out || PEM_write_bio_PrivateKey(out.get(), key, nullptr, nullptr, 0, nullptr, nullptr) != 1) fail("writing " + path);
}

void write_certificate(const std::string& path, X509* cert) {
  Bio out(BIO_new_file(path.c_str(), "w"));
  if (!out || PEM_write_bio_X509(out.get(), cert) != 1) fail("writing " + path);
}

Key read_key(const std::string& path) {
  Bio in(BIO_new_file(path.c_str(), "r"));
  ERR_clear_error();
  if (!in) return nullptr;
  Key key(PEM_read_bio_PrivateKey(in.get(), nullptr, nullptr, nullptr));
  ERR_clear_error();
  return key;
}

Cert read_certificate(const std::string& path) {
  Bio in(BIO_new_file(path.c_str(), "r"));
  ERR_clear_error();
  if (!in) return nullptr;
  Cert cert(PEM_read_bio_X509(in.get(), nullptr, nullptr, nullptr));
  ERR_clear_error();
  return cert;
}

}  // namespace mvip::pki::ossl
