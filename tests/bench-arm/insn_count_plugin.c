/* A QEMU TCG plugin that counts the guest instructions executed between calls of two marker
 * functions, stride_probe_begin() and stride_probe_end() (found by symbol name), and writes one
 * count per region, a line each, to the file named by its `out=` argument (default: stderr).
 *
 * Counting: every translation block adds its instruction count to one counter as it starts (an
 * inline add, no callback). The markers' first instructions take the counter's value, so a
 * region's count is every instruction from just after the begin marker's block to the end
 * marker's block, inclusive: a constant offset, which the probe's empty region measures.
 *
 * With `profile=FILE` it also writes, at exit, the instructions of the whole run per function
 * (each block counted to the symbol of its first instruction), for finding where a call spends.
 *
 * The plugin API's header (qemu-plugin.h) is not packaged with Debian's qemu-user: the few
 * declarations used are written out here, as in QEMU 7.2's include/qemu/qemu-plugin.h. */
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#define STRIDE_PLUGIN_EXPORT __attribute__((visibility("default")))

typedef uint64_t qemu_plugin_id_t;
typedef struct qemu_info_t qemu_info_t; /* not read */
struct qemu_plugin_tb;
struct qemu_plugin_insn;

enum qemu_plugin_cb_flags { QEMU_PLUGIN_CB_NO_REGS, QEMU_PLUGIN_CB_R_REGS, QEMU_PLUGIN_CB_RW_REGS };
enum qemu_plugin_op { QEMU_PLUGIN_INLINE_ADD_U64 };

typedef void (*qemu_plugin_vcpu_tb_trans_cb_t)(qemu_plugin_id_t id, struct qemu_plugin_tb* tb);
typedef void (*qemu_plugin_vcpu_udata_cb_t)(unsigned int vcpu_index, void* userdata);
typedef void (*qemu_plugin_udata_cb_t)(qemu_plugin_id_t id, void* userdata);

void qemu_plugin_register_vcpu_tb_trans_cb(qemu_plugin_id_t id, qemu_plugin_vcpu_tb_trans_cb_t cb);
void qemu_plugin_register_vcpu_tb_exec_inline(struct qemu_plugin_tb* tb, enum qemu_plugin_op op,
                                              void* ptr, uint64_t imm);
void qemu_plugin_register_vcpu_insn_exec_cb(struct qemu_plugin_insn* insn,
                                            qemu_plugin_vcpu_udata_cb_t cb,
                                            enum qemu_plugin_cb_flags flags, void* userdata);
void qemu_plugin_register_atexit_cb(qemu_plugin_id_t id, qemu_plugin_udata_cb_t cb, void* userdata);
size_t qemu_plugin_tb_n_insns(const struct qemu_plugin_tb* tb);
struct qemu_plugin_insn* qemu_plugin_tb_get_insn(const struct qemu_plugin_tb* tb, size_t idx);
const char* qemu_plugin_insn_symbol(const struct qemu_plugin_insn* insn);
void qemu_plugin_outs(const char* string);

STRIDE_PLUGIN_EXPORT int qemu_plugin_version = 1;

static uint64_t executed;     /* guest instructions so far (single vCPU: qemu-user, one thread) */
static uint64_t region_start; /* `executed` at the last begin marker */
static int in_region;
static FILE* out;
static const char kBegin[] = "stride_probe_begin";
static const char kEnd[] = "stride_probe_end";
static char marker_begin, marker_end; /* their addresses tell the callbacks apart */

/* The profile: per symbol (qemu's symbol strings are stable, so their addresses are the keys). */
#define PROFILE_SLOTS 8192
static struct {
  const char* symbol;
  uint64_t executed;
} profile[PROFILE_SLOTS];
static FILE* profile_out;

static uint64_t* profile_counter(const char* symbol) {
  size_t slot = ((uintptr_t)symbol >> 3) % PROFILE_SLOTS;
  for (size_t n = 0; n < PROFILE_SLOTS; ++n, slot = (slot + 1) % PROFILE_SLOTS) {
    if (profile[slot].symbol == symbol || profile[slot].symbol == NULL) {
      profile[slot].symbol = symbol;
      return &profile[slot].executed;
    }
  }
  return NULL;
}

static void on_marker(unsigned int vcpu_index, void* userdata) {
  (void)vcpu_index;
  if (userdata == &marker_begin) {
    region_start = executed;
    in_region = 1;
    return;
  }
  if (!in_region) {
    qemu_plugin_outs("stride insn_count: stride_probe_end without stride_probe_begin\n");
    return;
  }
  in_region = 0;
  fprintf(out, "%llu\n", (unsigned long long)(executed - region_start));
  fflush(out);
}

static void on_translate(qemu_plugin_id_t id, struct qemu_plugin_tb* tb) {
  (void)id;
  const size_t n = qemu_plugin_tb_n_insns(tb);
  qemu_plugin_register_vcpu_tb_exec_inline(tb, QEMU_PLUGIN_INLINE_ADD_U64, &executed, n);
  /* A call starts a block: a marker's entry is the first instruction of its block. */
  const char* symbol = qemu_plugin_insn_symbol(qemu_plugin_tb_get_insn(tb, 0));
  if (profile_out != NULL) {
    uint64_t* counter = profile_counter(symbol != NULL ? symbol : "?");
    if (counter != NULL) {
      qemu_plugin_register_vcpu_tb_exec_inline(tb, QEMU_PLUGIN_INLINE_ADD_U64, counter, n);
    }
  }
  if (symbol == NULL) return;
  void* marker = strcmp(symbol, kBegin) == 0 ? &marker_begin
                 : strcmp(symbol, kEnd) == 0 ? &marker_end
                                             : NULL;
  if (marker != NULL) {
    qemu_plugin_register_vcpu_insn_exec_cb(qemu_plugin_tb_get_insn(tb, 0), on_marker,
                                           QEMU_PLUGIN_CB_NO_REGS, marker);
  }
}

static void on_exit(qemu_plugin_id_t id, void* userdata) {
  (void)id, (void)userdata;
  if (out != stderr) fclose(out);
  if (profile_out == NULL) return;
  for (size_t slot = 0; slot < PROFILE_SLOTS; ++slot) {
    if (profile[slot].symbol != NULL && profile[slot].executed != 0) {
      fprintf(profile_out, "%llu %s\n", (unsigned long long)profile[slot].executed,
              profile[slot].symbol);
    }
  }
  fclose(profile_out);
}

STRIDE_PLUGIN_EXPORT int qemu_plugin_install(qemu_plugin_id_t id, const qemu_info_t* info, int argc,
                                             char** argv) {
  (void)info;
  out = stderr;
  for (int i = 0; i < argc; ++i) {
    if (strncmp(argv[i], "out=", 4) == 0) {
      out = fopen(argv[i] + 4, "w");
      if (out == NULL) {
        fprintf(stderr, "stride insn_count: cannot write %s\n", argv[i] + 4);
        return 1;
      }
    } else if (strncmp(argv[i], "profile=", 8) == 0) {
      profile_out = fopen(argv[i] + 8, "w");
      if (profile_out == NULL) {
        fprintf(stderr, "stride insn_count: cannot write %s\n", argv[i] + 8);
        return 1;
      }
    } else {
      fprintf(stderr, "stride insn_count: unknown argument '%s' (out=FILE, profile=FILE)\n",
              argv[i]);
      return 1;
    }
  }
  qemu_plugin_register_vcpu_tb_trans_cb(id, on_translate);
  qemu_plugin_register_atexit_cb(id, on_exit, NULL);
  return 0;
}
