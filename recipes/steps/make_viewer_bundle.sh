#!/usr/bin/env bash
# A viewer bundle for one sentence (viewer/README.md): what the browser viewer loads.
#
#   recipes/steps/make_viewer_bundle.sh [options] --mesh REST.off --keys KEYS --trajectory TRAJ.f32 OUT
#
# Runs tdeform on the trajectory (float32 T1x..T3y in mm at --rate, 200 Hz) at --fps (25) and
# writes OUT/manifest.json (rest mesh, faces, key vertices, file names), OUT/positions.f32
# (little-endian float32, frames x vertices x 3: one compact file instead of OBJ files),
# OUT/predicted.f32 (the trajectory) and, when given, OUT/reference.f32 and OUT/audio.wav.
#
# Options:
#   --registration FILE | --ref-positions "T1x T1y T2x T2y T3x T3y"   tdeform's registration
#   --reference REF.f32   reference tracks for the plot         --wav FILE   the sentence's sound
#   --context OBJ         a context mesh (repeatable), e.g. the Badin model's badin_palate.obj
#   --context-axes AXES --context-scale S   its frame -> the tongue's (Badin: -x,z,y and 1000)
#   --positions RAW.f32   an existing tdeform --raw vertex stream at --fps (tdeform is not run)
#   --model M             tdeform's deformation model: smooth (no triangle turns over) or paper [smooth]
#   --subdivide N         show the tongue subdivided N times (tdeform --subdivide: smooth, the
#                         deformed vertices kept)                                       [0]
#   --title TEXT          shown by the viewer               --synthetic   mark the data synthetic
#   --no-app              data only (by default the viewer's files are copied in too, so the
#                         folder is a complete page: python3 -m http.server -d OUT 8000)
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
app=${GLOSSA_VIEWER:-${GLOSSA_BUILD:-$root/build}/share/glossa/viewer}
mesh="" keys="" trajectory="" positions="" registration="" ref_positions="" reference="" wav="" context=() context_axes="x,y,z" context_scale=1
fps=25 rate=200 title="" synthetic=false no_app=false subdivide=0 model=smooth
. "$root/recipes/utils/parse_options.sh"
reg=()
[ -n "$registration" ] && reg=(--registration "$registration")
[ -n "$ref_positions" ] && reg=(--ref-positions "$ref_positions")
$no_app && app=""
[ $# -eq 1 ] && [ -n "$mesh" ] && [ -n "$keys" ] && [ -n "$trajectory" ] || { sed -n '4p' "$0" >&2; exit 2; }
out=$1
mkdir -p "$out"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
if [ -n "$positions" ]; then
  [ "$subdivide" = 0 ] || { echo "$0: --positions are the mesh's own vertices: no --subdivide with them" >&2; exit 2; }
  cp "$positions" "$tmp/positions.f32"
else
  shown=()
  if [ "$subdivide" != 0 ]; then
    # the rest mesh as the frames are shown: its faces and rest positions go into the manifest
    shown=(--subdivide "$subdivide" --save-mesh "$tmp/rest.obj")
  fi
  tdeform --model "$model" -m "$mesh" -k "$keys" "${reg[@]}" "${shown[@]}" --rate "$rate" --fps "$fps" --raw "$tmp/positions.f32" "$trajectory"
  [ "$subdivide" = 0 ] || mesh=$tmp/rest.obj
fi
cp "$trajectory" "$tmp/predicted.f32"
[ -z "$reference" ] || cp "$reference" "$tmp/reference.f32"
[ -z "$wav" ] || cp "$wav" "$tmp/audio.wav"
mesh=$(cd "$(dirname "$mesh")" && pwd)/$(basename "$mesh")
keys=$(cd "$(dirname "$keys")" && pwd)/$(basename "$keys")
ctx_abs=()
for c in "${context[@]}"; do ctx_abs+=("$(cd "$(dirname "$c")" && pwd)/$(basename "$c")"); done
cd "$tmp"
MESH=$mesh KEYS=$keys FPS=$fps RATE=$rate TITLE=${title:-$(basename "$trajectory" .f32)} SYNTH=$($synthetic && echo 1 || echo 0) AXES=$context_axes SCALE=$context_scale \
HAVE_REF=${reference:+1} HAVE_WAV=${wav:+1} perl -MJSON::PP -e '
  sub read_mesh {  # OFF or OBJ -> (positions, faces), triangles only
    my ($path) = @_; open my $f, "<", $path or die "$path: $!\n"; my (@p, @t);
    if ($path =~ /\.off$/i) {
      my @tok; while (<$f>) { s/#.*//; push @tok, split } shift @tok eq "OFF" or die "$path: not an OFF file\n";
      my ($nv, $nf) = splice @tok, 0, 3; push @p, map { 0 + $_ } splice @tok, 0, 3 * $nv;
      for (1 .. $nf) { my $n = shift @tok; die "$path: face with $n corners\n" unless $n == 3; push @t, map { 0 + $_ } splice @tok, 0, 3 }
    } else {
      while (<$f>) { my @w = split; next unless @w;
        if ($w[0] eq "v") { push @p, @w[1 .. 3] }
        elsif ($w[0] eq "f") { my @c = map { (split m{/})[0] - 1 } @w[1 .. $#w]; push @t, @c[0, $_, $_ + 1] for 1 .. $#c - 1 } }
      @p = map { 0 + $_ } @p }
    return (\@p, \@t) }
  my ($rest, $faces) = read_mesh($ENV{MESH});
  my $nv = @$rest / 3;
  open my $k, "<", $ENV{KEYS} or die "$ENV{KEYS}: $!\n"; my %keys;
  while (<$k>) { next if /^#/; my @w = split; $keys{$w[0]} = 0 + $w[1] if @w >= 2 }
  my $bytes = -s "positions.f32"; my $frames = $bytes / (12 * $nv);
  die "positions.f32: not whole frames of $nv vertices\n" if $frames != int $frames;
  my @axes = split /,/, $ENV{AXES}; my %ix = (x => 0, y => 1, z => 2);
  my @context;
  for my $c (@ARGV) {
    my ($p, $t) = read_mesh($c); my @q;
    for (my $i = 0; $i < @$p; $i += 3) { for my $spec (@axes) { my $ax = $spec; my $s = ($ax =~ s/^-//) ? -1 : 1; push @q, $s * $ENV{SCALE} * $p->[$i + $ix{$ax}] } }
    (my $name = $c) =~ s{.*/|\.[^.]*$}{}g; push @context, { name => $name, positions => \@q, faces => $t } }
  my %m = (format => "glossa-viewer-bundle 1", title => $ENV{TITLE}, synthetic => $ENV{SYNTH} ? JSON::PP::true : JSON::PP::false,
           fps => 0 + $ENV{FPS}, frames => $frames, vertices => $nv, rest => $rest, faces => $faces, keys => \%keys,
           positions => "positions.f32",
           tracks => { rate => 0 + $ENV{RATE}, channels => [qw(T1x T1y T2x T2y T3x T3y)], predicted => "predicted.f32",
                       ($ENV{HAVE_REF} ? (reference => "reference.f32") : ()) },
           ($ENV{HAVE_WAV} ? (audio => "audio.wav") : ()), context => \@context);
  open my $o, ">", "manifest.json" or die; print $o JSON::PP->new->canonical->encode(\%m), "\n";
' "${ctx_abs[@]}"
cd - >/dev/null
if [ -n "$app" ]; then
  [ -s "$app/index.html" ] || { echo "$0: no viewer at $app (build it: make)" >&2; exit 1; }
  cp -r "$app"/. "$tmp/"
fi
# complete files only: the bundle appears when everything is written
for f in "$tmp"/*; do rm -rf "$out/$(basename "$f")"; mv "$f" "$out/"; done
echo "$0: $(basename "$out"): $(perl -MJSON::PP -e 'local $/; my $m = decode_json(<STDIN>); print "$m->{frames} frames of $m->{vertices} vertices at $m->{fps} fps"' < "$out/manifest.json")" >&2
# SPDX-License-Identifier: GPL-3.0-or-later
