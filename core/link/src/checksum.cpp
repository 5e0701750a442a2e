#include "gs/link/checksum.h"

namespace gs {

namespace {

unsigned ones_complement_sum(const uint8_t* data, size_t size) {
  unsigned sum = 0;
  for (size_t i = 0; i < size; ++i) {
    sum += data[i];
    sum = (sum & 0xFFU) + (sum >> 8);  // end-around carry
  }
  return sum;
}

}  // namespace

uint8_t sum_complement8(const uint8_t* data, size_t size) {
  return static_cast<uint8_t>(~ones_complement_sum(data, size));
}

bool sum_complement8_ok(const uint8_t* data, size_t size, uint8_t checksum) {
  unsigned sum = ones_complement_sum(data, size) + checksum;
  sum = (sum & 0xFFU) + (sum >> 8);
  return static_cast<uint8_t>(~sum) == 0;
}

}  // namespace gs
