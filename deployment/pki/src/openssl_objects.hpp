// The few libcrypto operations mvip-pki needs, each owning its objects.
#pragma once

#include <openssl/evp.h>
#include <openssl/x509.h>

#include <chrono>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace mvip::pki::ossl {

struct KeyFree { void operator()(EVP_PKEY* k) const { EVP_PKEY_free(k); } };
struct CertFree { void operator()(X509* c) const { X509_free(c); } };
using Key = std::unique_ptr<EVP_PKEY, KeyFree>;
using Cert = std::unique_ptr<X509, CertFree>;

// An ECDSA P-256 key (both stacks' PKI-DH accept ECDSA-SHA256 identities).
Key make_key();

struct CertRequest {
  std::vector<std::pair<std::string, std::string>> subject;  // e.g. {{"O","MVIP"},{"CN","control"}}
  long serial = 1;
  std::chrono::seconds valid_for{0};
  bool ca = false;
};
// Signed by (issuer, issuer_key); self-signed when issuer is null.
Cert make_certificate(const CertRequest& request, EVP_PKEY* key, X509* issuer, EVP_PKEY* issuer_key);

// The first byte of SHA-256 over the DER subject: what both stacks put
// (shifted) into the first byte of a secure participant's GUID prefix.
unsigned char subject_hash_byte(const std::vector<std::pair<std::string, std::string>>& subject);

std::string subject_rfc2253(X509* cert);
std::string common_name(X509* cert);
std::chrono::system_clock::time_point not_after(X509* cert);
bool signed_by(X509* cert, X509* ca);

// detached S/MIME (text/plain), as `openssl smime -sign -text` writes it.
std::string smime_sign(const std::string& text, X509* signer, EVP_PKEY* key);

void write_key(const std::string& path, EVP_PKEY* key);  // mode 0600
void write_certificate(const std::string& path, X509* cert);
Key read_key(const std::string& path);    // null when missing or unreadable
Cert read_certificate(const std::string& path);  // null when missing or unreadable

}  // namespace mvip::pki::ossl
