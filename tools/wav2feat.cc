// SPDX-License-Identifier: GPL-3.0-or-later
// wav2feat — HCopy's speech analysis: audio to HTK MFCC (or FBANK) parameter files.
//
// In:  any file libsndfile reads (WAV, FLAC, AIFF, ...), 16-bit scale as HTK reads it; HTK
//      configuration files (-C) with HCopy's keys (TARGETKIND, TARGETRATE, WINDOWSIZE, ...).
// Out: HTK parameter files (big-endian), e.g. MFCC_0_D_A.
//
// As HCopy saves: with the _K checksum unless SAVEWITHCRC = F (or with it when TARGETKIND says
// _K), big-endian unless NATURALWRITEORDER = T.
//
// SOURCERATE in the configuration fixes the rate the analysis (and so the models) expect: a
// file at another rate is an error unless --resample lets libsamplerate convert it.
//
// Example:
//   wav2feat -C recipes/mandarin/conf/mfcc.conf cmn_0001.wav cmn_0001.mfc
//   wav2feat -C mfcc.conf -S wav2mfc.scp

#include "cli/cli.h"
#include "cli/file_batch.h"
#include "glossa/audio/speech_analysis.h"
#include "glossa/io/htk_config.h"
#include "glossa/io/htk_param.h"
#include "glossa/util/error.h"

namespace {

using namespace glossa;

struct Options {
  std::vector<std::string> args, configs;
  std::string script;
  int channel = 0;  // 1-based; 0 = the file must be mono
  bool resample = false, echo = false;
};

int run(const Options& o, int argc, char** argv) {
  if (o.echo) cli::echo_command_line(argc, argv);
  const std::string where = o.configs.empty() ? "configuration" : o.configs.back();
  const io::HtkConfig config = io::read_htk_configs(o.configs);
  const audio::MfccConfig m = audio::mfcc_config(config, where);
  io::ParamWriteOptions save;
  const auto target = config.get("TARGETKIND");
  save.crc = config.get_bool("SAVEWITHCRC").value_or(true) || (target && io::ParamKind::parse(*target).has(io::qual::K));
  if (config.get_bool("NATURALWRITEORDER").value_or(false)) save.order = io::native_order();
  return io::FileBatch(o.args, o.script).run("wav2feat", [&](const io::FilePair& f) {
    io::write_param_file(f.out, audio::analyse_sound_file(f.in, m, {o.channel, o.resample}), save);
  });
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  CLI::App app{
      "Audio to HTK MFCC/FBANK parameter files, as HCopy computes them.\n"
      "Usage: wav2feat [-C config] [options] IN OUT | wav2feat [-C config] -S list",
      "wav2feat"};
  app.add_option("FILES", o.args, "IN OUT (IN '-' = stdin, OUT '-' = stdout)")->type_name("FILE");
  app.add_option("-C,--config", o.configs, "HTK configuration file (repeatable, later wins)")->type_name("FILE")->allow_extra_args(false);
  app.add_option("-S,--script", o.script, "script file of 'IN OUT' pairs")->type_name("FILE");
  app.add_option("--channel", o.channel, "use this channel (1-based) of a multi-channel file")->check(CLI::Range(1, 64));
  app.add_flag("--resample", o.resample, "convert audio at another rate to SOURCERATE (libsamplerate)");
  app.add_flag("-A", o.echo, "echo the command line to stderr");
  return cli::run(app, argc, argv, [&] { return run(o, argc, argv); });
}
