// Content keys (content_key.h): SHA-1 and the code version.
#include "touchdown/eval/content_key.h"

#include <boost/uuid/detail/sha1.hpp>
#include <cstdio>

#ifndef TOUCHDOWN_CODE_VERSION
#define TOUCHDOWN_CODE_VERSION "touchdown (unknown version)"
#endif

namespace touchdown::eval {

const std::string& CodeVersion() {
  static const std::string v = TOUCHDOWN_CODE_VERSION;
  return v;
}

std::string ContentHash(const std::string& text) {
  boost::uuids::detail::sha1 sha;
  sha.process_bytes(text.data(), text.size());
  boost::uuids::detail::sha1::digest_type digest;
  sha.get_digest(digest);
  char hex[41];
  for (int i = 0; i < 5; ++i) std::snprintf(hex + 8 * i, 9, "%08x", digest[i]);
  return std::string(hex, 40);
}

}  // namespace touchdown::eval
