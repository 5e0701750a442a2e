#include "gs/link/crc.h"

#include <array>
#include <stdexcept>
#include <string>

namespace gs {

uint64_t crc_remainder(std::string_view message_bits, uint64_t divisor, int degree) {
  if (degree < 1 || degree > 62) throw std::invalid_argument("crc_remainder: degree must be in [1, 62]");
  if (((divisor >> degree) & 1U) == 0)
    throw std::invalid_argument("crc_remainder: the divisor's leading (x^degree) coefficient must be 1");
  // Shift register long division: the register holds the running remainder.
  const uint64_t top = 1ULL << degree;
  uint64_t reg = 0;
  auto shift_in = [&](unsigned bit) {
    reg = (reg << 1) | bit;
    if (reg & top) reg ^= divisor;
  };
  for (size_t i = 0; i < message_bits.size(); ++i) {
    const char ch = message_bits[i];
    if (ch != '0' && ch != '1')
      throw std::invalid_argument("crc_remainder: character " + std::to_string(i + 1) + " is not a bit");
    shift_in(ch == '1' ? 1U : 0U);
  }
  for (int i = 0; i < degree; ++i) shift_in(0);  // the degree zeros of padding
  return reg;
}

namespace {

constexpr uint8_t kPoly = 0x07;

constexpr std::array<uint8_t, 256> make_table() {
  std::array<uint8_t, 256> t{};
  for (int b = 0; b < 256; ++b) {
    auto r = static_cast<uint8_t>(b);
    for (int i = 0; i < 8; ++i) r = static_cast<uint8_t>((r & 0x80) ? (r << 1) ^ kPoly : (r << 1));
    t[static_cast<size_t>(b)] = r;
  }
  return t;
}

constexpr std::array<uint8_t, 256> kTable = make_table();

}  // namespace

uint8_t crc8(const uint8_t* data, size_t size) {
  uint8_t crc = 0;
  for (size_t i = 0; i < size; ++i) crc = kTable[crc ^ data[i]];
  return crc;
}

namespace {

constexpr uint16_t kPoly16 = 0x1021;

uint16_t crc16_step(uint16_t crc, unsigned bit) {
  const unsigned top = (crc >> 15) ^ bit;
  crc = static_cast<uint16_t>(crc << 1);
  return top ? static_cast<uint16_t>(crc ^ kPoly16) : crc;
}

}  // namespace

uint16_t crc16_bits(const BitFrame& frame, int begin, int nbits) {
  uint16_t crc = 0xFFFF;
  for (int i = begin; i < begin + nbits; ++i) crc = crc16_step(crc, frame.bit(i) ? 1U : 0U);
  return crc;
}

uint16_t crc16(const uint8_t* data, size_t size) {
  uint16_t crc = 0xFFFF;
  for (size_t i = 0; i < size; ++i)
    for (int b = 7; b >= 0; --b) crc = crc16_step(crc, (data[i] >> b) & 1U);
  return crc;
}

}  // namespace gs
