#pragma once
// Cyclic redundancy checks. The generic routine is the long division of §6.1.2
// on a bit string; crc8() is the table-driven CRC-8 the link uses (poly 0x07,
// init 0, no reflection, xorout 0: CRC-8/SMBUS, check value 0xF4).
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "gs/link/bits.h"

namespace gs {

// Remainder of (message · x^degree) divided by `divisor`, where divisor holds the
// degree+1 polynomial coefficients MSB first (x^3+x^2+x is 0b1110, degree 3) and
// message is a string of '0'/'1'. Returns the degree-bit remainder.
uint64_t crc_remainder(std::string_view message_bits, uint64_t divisor, int degree);

uint8_t crc8(const uint8_t* data, size_t size);

// CRC-16/CCITT-FALSE (poly 0x1021, init 0xFFFF, no reflection, xorout 0; check
// value 0x29B1) over `nbits` bits of `frame` from bit `begin`: the compact frames are
// not whole bytes. crc16() is the same over bytes.
uint16_t crc16_bits(const BitFrame& frame, int begin, int nbits);
uint16_t crc16(const uint8_t* data, size_t size);

}  // namespace gs
