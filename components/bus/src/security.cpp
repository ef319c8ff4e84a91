#include "mvip/bus/security.hpp"

#include <openssl/bio.h>
#include <openssl/err.h>
#include <openssl/pem.h>
#include <openssl/pkcs7.h>
#include <openssl/x509.h>
#include <openssl/x509v3.h>

#include <filesystem>
#include <fstream>
#include <memory>

namespace mvip::bus {

namespace {

template <auto Free>
struct Deleter {
  template <class T>
  void operator()(T* p) const { Free(p); }
};
using Bio = std::unique_ptr<BIO, Deleter<BIO_free_all>>;
using Cert = std::unique_ptr<X509, Deleter<X509_free>>;
using Key = std::unique_ptr<EVP_PKEY, Deleter<EVP_PKEY_free>>;
using Pkcs7 = std::unique_ptr<PKCS7, Deleter<PKCS7_free>>;
using Store = std::unique_ptr<X509_STORE, Deleter<X509_STORE_free>>;

[[noreturn]] void refuse(const ParticipantConfig& c, const std::string& file, const std::string& what) {
  ERR_clear_error();
  throw SecurityError("DDS Security file '" + file + "' " + what + "; refusing to create participant '" + c.name +
                      "' (make or renew the files with mvip-pki, docs/security.md)");
}

Bio open_file(const ParticipantConfig& c, const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) refuse(c, path, "is missing");
  Bio bio(BIO_new_file(path.c_str(), "r"));
  if (!bio) refuse(c, path, "cannot be read");
  return bio;
}

Cert read_certificate(const ParticipantConfig& c, const std::string& path) {
  Bio bio = open_file(c, path);
  Cert cert(PEM_read_bio_X509(bio.get(), nullptr, nullptr, nullptr));
  if (!cert) refuse(c, path, "is not a PEM certificate");
  return cert;
}

std::string name_entry(X509_NAME* name, int nid) {
  const int at = X509_NAME_get_index_by_NID(name, nid, -1);
  if (at < 0) return {};
  const ASN1_STRING* s = X509_NAME_ENTRY_get_data(X509_NAME_get_entry(name, at));
  return std::string(reinterpret_cast<const char*>(ASN1_STRING_get0_data(s)), ASN1_STRING_length(s));
}

void check_identity(const ParticipantConfig& c, const SecurityFiles& f, X509* ca) {
  Cert cert = read_certificate(c, f.certificate);
  if (X509_verify(cert.get(), X509_get0_pubkey(ca)) != 1) refuse(c, f.certificate, "is not signed by the CA " + f.ca);
  if (X509_cmp_current_time(X509_get0_notBefore(cert.get())) >= 0) refuse(c, f.certificate, "is not valid yet");
  if (X509_cmp_current_time(X509_get0_notAfter(cert.get())) <= 0) refuse(c, f.certificate, "has expired");
  X509_NAME* subject = X509_get_subject_name(cert.get());
  const std::string cn = name_entry(subject, NID_commonName);
  if (cn != c.name) refuse(c, f.certificate, "is the identity of '" + cn + "', not of '" + c.name + "'");
  const std::string unit = name_entry(subject, NID_organizationalUnitName);
  if (unit.rfind(stack_unit_prefix(c.stack), 0) != 0) {
    refuse(c, f.certificate, "is for stack '" + unit + "', not " + to_string(c.stack));
  }
  Bio bio = open_file(c, f.private_key);
  Key key(PEM_read_bio_PrivateKey(bio.get(), nullptr, nullptr, nullptr));
  if (!key) refuse(c, f.private_key, "is not a PEM private key");
  if (X509_check_private_key(cert.get(), key.get()) != 1) refuse(c, f.private_key, "is not the key of " + f.certificate);
}

// An S/MIME document is good when the CA itself signed it (both vendors
// trust the permissions CA alone, no chain).
void check_signed_document(const ParticipantConfig& c, const std::string& path, X509* ca, const std::string& ca_path) {
  Bio bio = open_file(c, path);
  BIO* content = nullptr;
  Pkcs7 p7(SMIME_read_PKCS7(bio.get(), &content));
  Bio content_owner(content);
  if (!p7) refuse(c, path, "is not an S/MIME signed document");
  Store store(X509_STORE_new());
  X509_STORE_add_cert(store.get(), ca);
  Bio out(BIO_new(BIO_s_mem()));
  if (PKCS7_verify(p7.get(), nullptr, store.get(), content, out.get(), PKCS7_TEXT) != 1) {
    refuse(c, path, "is not signed by the CA " + ca_path);
  }
}

}  // namespace

std::string stack_unit_prefix(Stack stack) { return std::string(to_string(stack)) + "."; }

SecurityFiles security_files_in(const std::string& dir, const std::string& name, Stack stack) {
  const std::string id = dir + "/identities/" + name + "." + to_string(stack);
  return SecurityFiles{dir + "/ca.pem", id + ".cert.pem", id + ".key.pem", dir + "/governance.p7s",
                       dir + "/permissions.p7s"};
}

SecurityFiles checked_security_files(const ParticipantConfig& c) {
  if (c.security_dir.empty()) {
    throw SecurityError("DDS Security is on and no security folder is configured (MVIP_SECURITY_DIR): refusing to "
                        "create participant '" + c.name + "'; make one with mvip-pki, or set MVIP_SECURITY=off "
                        "(tests of the bus seam only, docs/security.md)");
  }
  const std::string dir = std::filesystem::absolute(c.security_dir).lexically_normal().string();
  const SecurityFiles f = security_files_in(dir, c.name, c.stack);
  Cert ca = read_certificate(c, f.ca);
  if (X509_cmp_current_time(X509_get0_notAfter(ca.get())) <= 0) refuse(c, f.ca, "has expired");
  check_identity(c, f, ca.get());
  check_signed_document(c, f.governance, ca.get(), f.ca);
  check_signed_document(c, f.permissions, ca.get(), f.ca);
  return f;
}

namespace {
// Fast DDS 2.9 takes only "file://" (refuses "file:/abs"); Cyclone takes "file:".
std::string fast_uri(const std::string& path) { return "file://" + path; }
std::string uri(const std::string& path) { return "file:" + path; }
}  // namespace

std::vector<std::pair<std::string, std::string>> fastdds_security_properties(const SecurityFiles& f) {
  const std::string auth = "dds.sec.auth.builtin.PKI-DH.";
  const std::string access = "dds.sec.access.builtin.Access-Permissions.";
  return {{"dds.sec.auth.plugin", "builtin.PKI-DH"},
          {auth + "identity_ca", fast_uri(f.ca)},
          {auth + "identity_certificate", fast_uri(f.certificate)},
          {auth + "private_key", fast_uri(f.private_key)},
          {"dds.sec.access.plugin", "builtin.Access-Permissions"},
          {access + "permissions_ca", fast_uri(f.ca)},
          {access + "governance", fast_uri(f.governance)},
          {access + "permissions", fast_uri(f.permissions)},
          {"dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC"}};
}

std::vector<std::pair<std::string, std::string>> cyclone_security_properties(const SecurityFiles& f) {
#ifndef MVIP_CYCLONE_SECURITY_DIR
#error "MVIP_CYCLONE_SECURITY_DIR must name the folder of Cyclone's libdds_security_*.so"
#endif
  // Cyclone needs absolute plugin paths (shared/dds-facts.md).
  const std::string lib = MVIP_CYCLONE_SECURITY_DIR "/libdds_security_";
  return {{"dds.sec.auth.library.path", lib + "auth.so"},
          {"dds.sec.auth.library.init", "init_authentication"},
          {"dds.sec.auth.library.finalize", "finalize_authentication"},
          {"dds.sec.auth.identity_ca", uri(f.ca)},
          {"dds.sec.auth.identity_certificate", uri(f.certificate)},
          {"dds.sec.auth.private_key", uri(f.private_key)},
          {"dds.sec.access.library.path", lib + "ac.so"},
          {"dds.sec.access.library.init", "init_access_control"},
          {"dds.sec.access.library.finalize", "finalize_access_control"},
          {"dds.sec.access.permissions_ca", uri(f.ca)},
          {"dds.sec.access.governance", uri(f.governance)},
          {"dds.sec.access.permissions", uri(f.permissions)},
          {"dds.sec.crypto.library.path", lib + "crypto.so"},
          {"dds.sec.crypto.library.init", "init_crypto"},
          {"dds.sec.crypto.library.finalize", "finalize_crypto"}};
}

}  // namespace mvip::bus
