/*
 * rowguide-c-client: a minimal co-simulation client in plain C99 + POSIX,
 * written from docs/cosim-protocol.md alone (it does not use rowsim's C++
 * codec). It speaks protocol version 1 on stdin/stdout and lets rowguide,
 * through its C ABI (rowguide.h, librowguide.so), compute each command: the
 * shape of a controller on the implement's own computer.
 *
 *   rowsim run --controller exec:build/controller/clients/c/rowguide-c-client
 */
#include <errno.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "rowguide/rowguide.h"

#define MAX_FRAME_BYTES (64u << 20)
#define SAMPLE_BYTES 28u

/* Little-endian fields, byte by byte: independent of the host's order. */
static uint64_t get_le(const unsigned char* p, int bytes) {
  uint64_t value = 0;
  int i;
  for (i = 0; i < bytes; ++i) value |= (uint64_t)p[i] << (8 * i);
  return value;
}

static double get_f64(const unsigned char* p) {
  const uint64_t bits = get_le(p, 8);
  double value;
  memcpy(&value, &bits, sizeof value);
  return value;
}

static unsigned char* put_le(unsigned char* p, uint64_t value, int bytes) {
  int i;
  for (i = 0; i < bytes; ++i) p[i] = (unsigned char)(value >> (8 * i));
  return p + bytes;
}

static unsigned char* put_f64(unsigned char* p, double value) {
  uint64_t bits;
  memcpy(&bits, &value, sizeof bits);
  return put_le(p, bits, 8);
}

/* Reads exactly `size` bytes; 0 at end of input, -1 when it ends inside. */
static int read_exactly(unsigned char* buffer, size_t size) {
  size_t done = 0;
  while (done < size) {
    const ssize_t n = read(STDIN_FILENO, buffer + done, size - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return done == 0 ? 0 : -1;
    done += (size_t)n;
  }
  return 1;
}

static int write_all(const unsigned char* data, size_t size) {
  while (size > 0) {
    const ssize_t n = write(STDOUT_FILENO, data, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return 0;
    data += n;
    size -= (size_t)n;
  }
  return 1;
}

/* Sends one frame: u32 length (type + payload), u8 type, payload. */
static int send_frame(char type, const unsigned char* payload, size_t size) {
  unsigned char header[5];
  put_le(header, (uint64_t)size + 1, 4);
  header[4] = (unsigned char)type;
  return write_all(header, sizeof header) && write_all(payload, size);
}

static void send_error(const char* text) {
  unsigned char payload[1024];
  const size_t length = strlen(text) < sizeof payload - 4 ? strlen(text) : sizeof payload - 4;
  put_le(payload, length, 4);
  memcpy(payload + 4, text, length);
  send_frame('E', payload, 4 + length);
}

/* The next frame into *payload (grown as needed): its type, 0 at the end of
 * input, -1 for a broken frame. */
static int read_frame(unsigned char** payload, size_t* capacity, uint32_t* size) {
  unsigned char header[5];
  uint32_t length;
  const int got = read_exactly(header, sizeof header);
  if (got <= 0) return got;
  length = (uint32_t)get_le(header, 4);
  if (length == 0 || length > MAX_FRAME_BYTES) return -1;
  *size = length - 1;
  if (*size > *capacity) {
    unsigned char* grown = realloc(*payload, *size);
    if (grown == NULL) return -1;
    *payload = grown;
    *capacity = *size;
  }
  if (*size > 0 && read_exactly(*payload, *size) != 1) return -1;
  return header[4];
}

int main(void) {
  unsigned char* payload = NULL;
  size_t capacity = 0;
  uint32_t size = 0;
  rg_sample* samples = NULL;
  rg_controller* controller = NULL;
  uint64_t answered = 0;
  char reason[512];
  int status = 1; /* 0 once the session ended by the goodbye or the end of input */
  int type = read_frame(&payload, &capacity, &size);
  /* HELLO: magic, version, faces, 9 doubles, config byte count, config. */
  if (type != 'H' || size < 88 || memcmp(payload, "RGCS", 4) != 0) {
    send_error("expected a hello message");
    goto done;
  }
  if (get_le(payload + 4, 4) != 1) {
    send_error("protocol version not supported; rowguide-c-client speaks version 1");
    goto done;
  }
  {
    const uint32_t config_bytes = (uint32_t)get_le(payload + 84, 4);
    char* config = NULL;
    /* The count is checked against the frame before anything is allocated
     * or read by it (in 64 bits: 88 + a count near 2^32 must not wrap). */
    if ((uint64_t)size != 88 + (uint64_t)config_bytes ||
        memchr(payload + 88, '\0', config_bytes) != NULL ||
        (config = malloc((size_t)config_bytes + 1)) == NULL) {
      send_error("malformed hello message");
      goto done;
    }
    memcpy(config, payload + 88, config_bytes);
    config[config_bytes] = '\0';
    controller = rg_create(config, reason, sizeof reason);
    free(config);
    if (controller == NULL) {
      send_error(reason);
      goto done;
    }
  }
  {
    static const char name[] = "rowguide-c-client (rowguide through its C ABI)";
    unsigned char welcome[12 + sizeof name];
    memcpy(welcome, "RGCS", 4);
    put_le(welcome + 4, 1, 4);
    put_le(welcome + 8, sizeof name - 1, 4);
    memcpy(welcome + 12, name, sizeof name - 1);
    if (!send_frame('W', welcome, 12 + sizeof name - 1)) goto done;
  }
  for (;;) {
    type = read_frame(&payload, &capacity, &size);
    if (type == 0) { /* the simulator went away */
      status = 0;
      break;
    }
    if (type == 'G' && size == 8) {
      unsigned char goodbye[8];
      put_le(goodbye, answered, 8);
      if (send_frame('G', goodbye, sizeof goodbye)) status = 0;
      break;
    }
    if (type != 'S' || size < 24) {
      send_error("expected a scan or goodbye message");
      break;
    }
    {
      /* SCAN: u64 sequence, u32 face, f64 t_s, u32 count, count x 28-byte samples. */
      const uint64_t sequence = get_le(payload, 8);
      rg_scan scan;
      rg_command command;
      unsigned char reply[28];
      unsigned char* p = reply;
      uint32_t i;
      scan.face = (uint32_t)get_le(payload + 8, 4);
      scan.t_s = get_f64(payload + 12);
      scan.count = (uint32_t)get_le(payload + 20, 4);
      if (size != 24 + (uint64_t)SAMPLE_BYTES * scan.count) {
        send_error("malformed scan message");
        break;
      }
      free(samples);
      samples = malloc(sizeof *samples * (scan.count > 0 ? scan.count : 1));
      if (samples == NULL) break;
      for (i = 0; i < scan.count; ++i) {
        const unsigned char* s = payload + 24 + (size_t)SAMPLE_BYTES * i;
        samples[i].t_s = get_f64(s);
        samples[i].angle_rad = get_f64(s + 8);
        samples[i].range_m = get_f64(s + 16);
        samples[i].valid = (int32_t)(uint32_t)get_le(s + 24, 4);
      }
      scan.samples = samples;
      if (rg_step(controller, &scan, &command) != RG_OK) {
        send_error("rg_step failed");
        break;
      }
      /* COMMAND: u64 sequence, f64 voltage_v, f64 target_y_m, i32 target_found. */
      p = put_le(p, sequence, 8);
      p = put_f64(p, command.voltage_v);
      p = put_f64(p, command.target_y_m);
      put_le(p, (uint32_t)command.target_found, 4);
      if (!send_frame('C', reply, sizeof reply)) break;
      ++answered;
    }
  }
done:
  if (controller != NULL) rg_destroy(controller);
  free(samples);
  free(payload);
  return status;
}
