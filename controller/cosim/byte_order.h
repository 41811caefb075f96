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
  std::string text() {
    const std::uint32_t count = u32();
    require(count);
    std::string value(reinterpret_cast<const char*>(data_ + offset_), count);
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
