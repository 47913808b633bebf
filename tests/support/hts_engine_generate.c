/* SPDX-License-Identifier: GPL-3.0-or-later */
/* hts_engine_generate: what Debian's hts_engine API 1.10 makes of a voice for one label file.
 *
 *   hts_engine_generate [-a] [-r RATE] VOICE.htsvoice LABEL PARAMS.f32 STATES.lab
 *
 * Loads the voice, takes the label's lines as hts_engine's full-context labels (with -a their
 * times as the phoneme alignment, hts_engine's -vp; -r is its speaking rate), chooses the state
 * durations and generates the first stream's parameters, as HTS_Engine_synthesize does before
 * the vocoder. Writes the parameters (float32, one frame after another) and the state
 * durations as state-level labels ("start end name[k]", HTK's 100 ns units).
 * Exit 1 if hts_engine refuses the voice or the label. */
#include <HTS_engine.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int fail(const char* what, const char* file) {
  fprintf(stderr, "hts_engine_generate: %s: %s\n", file, what);
  return 1;
}

int main(int argc, char** argv) {
  int align = 0, a = 1;
  double rate = 1.0;
  for (; a < argc && argv[a][0] == '-'; ++a) {
    if (strcmp(argv[a], "-a") == 0) {
      align = 1;
    } else if (strcmp(argv[a], "-r") == 0 && a + 1 < argc) {
      rate = atof(argv[++a]);
    } else {
      break;
    }
  }
  if (argc - a != 4) {
    fprintf(stderr, "usage: hts_engine_generate [-a] [-r RATE] VOICE LABEL PARAMS.f32 STATES.lab\n");
    return 2;
  }
  char* voice = argv[a];
  const char *label = argv[a + 1], *params = argv[a + 2], *states = argv[a + 3];

  FILE* in = fopen(label, "r");
  if (!in) return fail("cannot read", label);
  char** lines = NULL;
  size_t n = 0;
  char buf[4096];
  while (fgets(buf, sizeof buf, in)) {
    buf[strcspn(buf, "\r\n")] = '\0';
    if (buf[0] == '\0') continue;
    lines = realloc(lines, (n + 1) * sizeof *lines);
    lines[n++] = strdup(buf);
  }
  fclose(in);
  if (n == 0) return fail("no labels", label);

  HTS_Engine engine;
  HTS_Engine_initialize(&engine);
  if (HTS_Engine_load(&engine, &voice, 1) != TRUE) return fail("hts_engine refuses the voice", voice);
  HTS_Engine_set_phoneme_alignment_flag(&engine, align ? TRUE : FALSE);
  HTS_Engine_set_speed(&engine, rate);
  if (HTS_Engine_generate_state_sequence_from_strings(&engine, lines, n) != TRUE)
    return fail("hts_engine chooses no state sequence", label);
  if (HTS_Engine_generate_parameter_sequence(&engine) != TRUE) return fail("hts_engine generates no parameters", label);

  /* The parameter stream as MLPG left it (the API's own getters read the vocoder's copy, which
   * only a speech stream has): public fields of HTS_engine.h's HTS_PStream. */
  const HTS_PStream* p = &engine.pss.pstream[0];
  FILE* out = fopen(params, "wb");
  if (!out) return fail("cannot write", params);
  for (size_t t = 0; t < p->length; ++t)
    for (size_t d = 0; d < p->vector_length; ++d) {
      const float f = (float)p->par[t][d];
      fwrite(&f, sizeof f, 1, out);
    }
  if (fclose(out) != 0) return fail("cannot write", params);

  /* the frame period in 100 ns, from the voice */
  const double period = 1e7 * (double)HTS_Engine_get_fperiod(&engine) / (double)HTS_Engine_get_sampling_frequency(&engine);
  const size_t per_phone = HTS_Engine_get_nstate(&engine);
  out = fopen(states, "w");
  if (!out) return fail("cannot write", states);
  double t = 0;
  for (size_t s = 0; s < HTS_Engine_get_total_state(&engine); ++s) {
    const char* name = strrchr(lines[s / per_phone], ' ');
    name = name ? name + 1 : lines[s / per_phone];
    const double d = (double)HTS_Engine_get_state_duration(&engine, s);
    fprintf(out, "%lld %lld %s[%zu]\n", (long long)(t * period + 0.5), (long long)((t + d) * period + 0.5), name, s % per_phone + 2);
    t += d;
  }
  if (fclose(out) != 0) return fail("cannot write", states);

  HTS_Engine_refresh(&engine); /* the label, state and parameter sequences: clear keeps them */
  HTS_Engine_clear(&engine);
  for (size_t i = 0; i < n; ++i) free(lines[i]);
  free(lines);
  return 0;
}
