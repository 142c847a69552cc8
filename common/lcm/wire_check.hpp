// Checks a received buffer against a message type's wire layout before lcm-gen's decoder sees it.
// LCM 1.3.1's generated decode() resizes every variable array to whatever its length field says
// before it looks at the bytes that are left (a forged num_states = 2^31 - 1 asks for 16 GB), its
// primitive decoders compute sizeof(T) * n in int (n >= 2^28 wraps and reads past the buffer), and a
// string length of 0 or less makes std::string::assign throw. This walk costs a few comparisons per
// field, allocates nothing, and accepts exactly the buffers that decode: the fingerprint matches,
// every length is non-negative and backed by bytes, and nothing trails the last field.
// The layouts come from lcmtypes/*.lcm (cmake/LcmWireSchema.cmake), so they cannot drift.
#pragma once

#include <cstddef>
#include <cstdint>

#include <shipsim/wire_schemas.hpp>

namespace shipsim::wire {

// Larger messages are refused before anything else (ours are below 60 KB).
inline constexpr std::size_t kMaxMessageBytes = 1u << 20;

enum class Verdict {
  kOk,
  kTooLarge,          // more than kMaxMessageBytes
  kWrongFingerprint,  // another type (or no type at all)
  kTruncated,         // the data ends before the fields it declares
  kBadLength,         // a negative array or string length, or one beyond any message
  kTrailingBytes,     // bytes after the last field
};

inline const char* to_string(Verdict v) {
  switch (v) {
    case Verdict::kOk: return "ok";
    case Verdict::kTooLarge: return "too large";
    case Verdict::kWrongFingerprint: return "wrong fingerprint";
    case Verdict::kTruncated: return "truncated";
    case Verdict::kBadLength: return "bad length";
    case Verdict::kTrailingBytes: return "trailing bytes";
  }
  return "?";
}

namespace detail {
inline std::int64_t read_be(const std::uint8_t* p, int bytes) {
  std::uint64_t v = 0;
  for (int i = 0; i < bytes; ++i) v = (v << 8) | p[i];
  // Sign-extend from `bytes` bytes.
  const int shift = 64 - 8 * bytes;
  return static_cast<std::int64_t>(v << shift) >> shift;
}
inline int element_bytes(Kind k) {
  switch (k) {
    case Kind::kI8: case Kind::kByte: case Kind::kBool: return 1;
    case Kind::kI16: return 2;
    case Kind::kI32: case Kind::kF32: return 4;
    case Kind::kI64: case Kind::kF64: return 8;
    case Kind::kString: return 0;
  }
  return 0;
}
inline bool is_integer(Kind k) {
  return k == Kind::kI8 || k == Kind::kI16 || k == Kind::kI32 || k == Kind::kI64;
}
// A length the remaining bytes cannot hold: truncated if a message could hold it, else absurd.
inline Verdict short_of(std::uint64_t needed) {
  return needed > kMaxMessageBytes ? Verdict::kBadLength : Verdict::kTruncated;
}
}  // namespace detail

inline Verdict check(const Schema& schema, std::int64_t fingerprint, const void* data,
                     std::size_t size) {
  using detail::read_be;
  if (size > kMaxMessageBytes) return Verdict::kTooLarge;
  const auto* p = static_cast<const std::uint8_t*>(data);
  if (size < 8) return Verdict::kTruncated;
  if (read_be(p, 8) != fingerprint) return Verdict::kWrongFingerprint;
  std::size_t pos = 8;
  // Values of the scalar integer fields read so far (array lengths refer to them); <= 64 fields.
  std::int64_t ints[64] = {};
  if (schema.num_fields > 64) return Verdict::kBadLength;
  for (std::int32_t i = 0; i < schema.num_fields; ++i) {
    const Field& f = schema.fields[i];
    std::uint64_t count = 1;
    for (std::int32_t d = 0; d < f.ndims; ++d) {
      const std::int64_t n = f.dims[d] >= 0 ? f.dims[d] : ints[-1 - f.dims[d]];
      if (n < 0) return Verdict::kBadLength;
      // The decoder allocates count elements at this level before it reads any: an inner
      // dimension of 0 could leave a huge outer one unbacked by bytes, so bound every level.
      count *= static_cast<std::uint64_t>(n);
      if (count > kMaxMessageBytes) return Verdict::kBadLength;
    }
    if (f.kind == Kind::kString) {
      for (std::uint64_t e = 0; e < count; ++e) {
        if (size - pos < 4) return Verdict::kTruncated;
        const std::int64_t len = read_be(p + pos, 4);  // including the terminating NUL
        pos += 4;
        if (len < 1) return Verdict::kBadLength;
        if (static_cast<std::uint64_t>(len) > size - pos) {
          return detail::short_of(static_cast<std::uint64_t>(len));
        }
        pos += static_cast<std::size_t>(len);
      }
      continue;
    }
    const int eb = detail::element_bytes(f.kind);
    const std::uint64_t need = count * static_cast<std::uint64_t>(eb);
    if (need > size - pos) return detail::short_of(need);
    if (f.ndims == 0 && detail::is_integer(f.kind)) ints[i] = read_be(p + pos, eb);
    pos += static_cast<std::size_t>(need);
  }
  return pos == size ? Verdict::kOk : Verdict::kTrailingBytes;
}

template <class Msg>
Verdict check(const void* data, std::size_t size) {
  return check(SchemaOf<Msg>::schema, Msg::getHash(), data, size);
}

}  // namespace shipsim::wire
