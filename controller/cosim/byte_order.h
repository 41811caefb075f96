// Little-endian integers and IEEE 754 doubles, written and read byte by byte
// so the wire format does not depend on the host's byte order. A double
// travels as its 64 bits unchanged: NaN payloads and the sign of zero too.
#ifndef ROWGUIDE_COSIM_BYTE_ORDER_H
#define ROWGUIDE_COSIM_BYTE_ORDER_H

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "rowguide/cosim_protocol.h"

namespace rowguide::cosim {

// Appends values to a byte buffer.
class ByteWriter {
 public:
  explicit ByteWriter(std::vector<std::uint8_t>* out) : out_(out) {}

  void u8(std::uint8_t value) { out_->push_back(value); }
  void u32(std::uint32_t value) { unsigned_le(value, 4); }
  void u64(std::uint64_t value) { unsigned_le(value, 8); }
  void i32(std::int32_t value) { u32(static_cast<std::uint32_t>(value)); }
  void f64(double value) {
    std::uint64_t bits = 0;
    std::memcpy(&bits, &value, sizeof bits);
    u64(bits);
  }
  void bytes(const void* data, std::size_t size) {
    const auto* begin = static_cast<const std::uint8_t*>(data);
    out_->insert(out_->end(), begin, begin + size);
  }
  // u32 byte count, then the bytes.
  void text(const std::string& value) {
    u32(static_cast<std::uint32_t>(value.size()));
    bytes(value.data(), value.size());
  }

 private:
  void unsigned_le(std::uint64_t value, int count) {
    for (int i = 0; i < count; ++i) out_->push_back(static_cast<std::uint8_t>(value >> (8 * i)));
  }
  std::vector<std::uint8_t>* out_;
};

// Reads values from a payload; every read past its end is a ProtocolError
// naming the message.
class ByteReader {
 public:
  ByteReader(const std::uint8_t* data, std::size_t size, const char* message)
      : data_(data), size_(size), message_(message) {}

  std::uint32_t u32() { return static_cast<std::uint32_t>(unsigned_le(4)); }
  std::uint64_t u64() { return unsigned_le(8); }
  std::int32_t i32() { return static_cast<std::int32_t>(u32()); }
  double f64() {
    const std::uint64_t bits = u64();
    double value = 0.0;
    std::memcpy(&value, &bits, sizeof value);
    return value;
  }
  void bytes(void* out, std::size_t count) {
    require(count);
    std::memcpy(out, data_ + offset_, count);
    offset_ += count;
  }
  // u32 byte count, then the bytes: UTF-8 without NUL, checked as it
  // arrives, so no peer's string reaches a log or a JSON file unchecked.
  std::string text() {
    const std::uint32_t count = u32();
    require(count);
    std::string value(reinterpret_cast<const char*>(data_ + offset_), count);
    const std::size_t bad = first_bad_utf8(value);
    if (bad != std::string::npos) {
      const auto byte = static_cast<unsigned>(static_cast<unsigned char>(value[bad]));
      throw ProtocolError(std::string(message_) + ": its text " +
                          (byte == 0 ? std::string("holds a NUL byte")
                                     : "is not UTF-8 (byte " + std::to_string(byte) + ")") +
                          " at offset " + std::to_string(bad) + " of " + std::to_string(count));
    }
    offset_ += count;
    return value;
  }

  std::size_t remaining() const { return size_ - offset_; }
  // The payload must end here: trailing bytes are as wrong as missing ones.
  void expect_end() const {
    if (offset_ != size_) {
      throw ProtocolError(std::string(message_) + ": " + std::to_string(size_ - offset_) +
                          " unexpected bytes after the message's end");
    }
  }

 private:
  // Where `text` stops being UTF-8 (RFC 3629: no overlong forms, no
  // surrogates, nothing above U+10FFFF) or holds a NUL; npos when it is fine.
  static std::size_t first_bad_utf8(const std::string& text) {
    std::size_t i = 0;
    while (i < text.size()) {
      const auto c = static_cast<unsigned char>(text[i]);
      if (c == 0) return i;
      if (c < 0x80) {
        ++i;
        continue;
      }
      std::size_t length = 0;
      std::uint32_t code = 0, least = 0;
      if ((c & 0xE0) == 0xC0)
        length = 2, code = c & 0x1F, least = 0x80;
      else if ((c & 0xF0) == 0xE0)
        length = 3, code = c & 0x0F, least = 0x800;
      else if ((c & 0xF8) == 0xF0)
        length = 4, code = c & 0x07, least = 0x10000;
      else
        return i;
      if (i + length > text.size()) return i;
      for (std::size_t k = 1; k < length; ++k) {
        const auto next = static_cast<unsigned char>(text[i + k]);
        if ((next & 0xC0) != 0x80) return i;
        code = (code << 6) | (next & 0x3F);
      }
      if (code < least || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF)) return i;
      i += length;
    }
    return std::string::npos;
  }

  void require(std::size_t count) const {
    if (count > size_ - offset_) {
      throw ProtocolError(std::string(message_) + ": the payload of " + std::to_string(size_) +
                          " bytes ends before its fields do");
    }
  }
  std::uint64_t unsigned_le(int count) {
    require(static_cast<std::size_t>(count));
    std::uint64_t value = 0;
    for (int i = 0; i < count; ++i)
      value |= static_cast<std::uint64_t>(data_[offset_ + i]) << (8 * i);
    offset_ += static_cast<std::size_t>(count);
    return value;
  }

  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t offset_ = 0;
  const char* message_;
};

}  // namespace rowguide::cosim

#endif  // ROWGUIDE_COSIM_BYTE_ORDER_H
