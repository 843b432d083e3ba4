/* The buffers nanopb's generated structs hold for the two callback fields (C, included by the
 * generated headers). Fixed size, no heap: exactly what FRI sends, 7 joints. */
#ifndef CAPEK_FRI_CALLBACK_TYPES_H
#define CAPEK_FRI_CALLBACK_TYPES_H
#include <stdint.h>

#define CAPEK_FRI_JOINTS 7

typedef struct {
  double value[CAPEK_FRI_JOINTS];
  uint8_t count; /* values decoded / to encode; decode fails on an 8th */
} capek_fri_joints_t;

typedef struct {
  int32_t value[CAPEK_FRI_JOINTS];
  uint8_t count;
} capek_fri_drives_t;

#endif
