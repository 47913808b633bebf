# SPDX-License-Identifier: GPL-3.0-or-later
# The libraries, split by dependency (cmake/GlossaLibrary.cmake builds each static and shared).
# The HMM side (util io feat hmm tree gen audio) always; mesh and synth with their components.

# util: errors, atomic output files, text parsing, the version (no dependencies)
# The git revision the programs were built from, rewritten at every build when it changes.
set(GLOSSA_REVISION_CC ${PROJECT_BINARY_DIR}/generated/revision.cc)
add_custom_target(glossa_revision
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${GLOSSA_REVISION_CC} -P ${PROJECT_SOURCE_DIR}/cmake/revision.cmake
  BYPRODUCTS ${GLOSSA_REVISION_CC}
  COMMENT "" VERBATIM)
glossa_library(util SOURCES
  util/error.cc
  util/atomic_file.cc
  util/text.cc
  util/glob.cc
  util/zeroed_buffer.cc
  util/version.cc
  ${GLOSSA_REVISION_CC})
add_dependencies(glossa_util_objects glossa_revision)
set_source_files_properties(util/version.cc PROPERTIES COMPILE_DEFINITIONS GLOSSA_VERSION="${PROJECT_VERSION}")

# io: HTK/HTS file formats and the EMA track readers (matio for MVIEW .mat files; zlib to
# look at their sizes before matio does)
glossa_library(io SOURCES
  io/param_kind.cc
  io/htk_param.cc
  io/raw_float.cc
  io/label.cc
  io/mlf.cc
  io/script.cc
  io/text_lines.cc
  io/prompts.cc
  io/window.cc
  io/textgrid.cc
  io/seconds_labels.cc
  io/phone_map.cc
  io/label_bounds.cc
  io/track.cc
  io/est_track.cc
  io/txy_track.cc
  io/table_track.cc
  io/mview_track.cc
  io/track_format.cc
  io/htk_config.cc
  io/lexicon.cc USES util PRIVATE PkgConfig::MATIO PkgConfig::ZLIB)

# feat: feature processing (libsamplerate for the anti-aliased resampler)
glossa_library(feat SOURCES
  feat/delta.cc
  feat/gap_fill.cc
  feat/resample.cc
  feat/lowpass.cc
  feat/normalise.cc
  feat/channel_map.cc
  feat/ema_features.cc USES io PRIVATE PkgConfig::SAMPLERATE)

# hmm: model sets, MMFs, Baum-Welch training, forced alignment (no Eigen, CGAL or audio libraries)
glossa_library(hmm SOURCES
  hmm/model_set.cc
  hmm/mmf.cc
  hmm/training_data.cc
  hmm/segments.cc
  hmm/accumulators.cc
  hmm/forward_backward.cc
  hmm/model_update.cc
  hmm/convergence.cc
  hmm/initialise.cc
  hmm/reestimate.cc
  hmm/hrest_arithmetic.cc
  hmm/stats_file.cc
  hmm/state_durations.cc
  hmm/joint_model.cc
  hmm/viterbi_align.cc
  hmm/transcription_alignment.cc
  hmm/backoff_bigram.cc
  hmm/word_network.cc
  hmm/grammar_network.cc
  hmm/dictionary.cc
  hmm/phone_contexts.cc
  hmm/recognition_network.cc
  hmm/recogniser.cc
  hmm/hvite_output.cc
  hmm/mixture_splitting.cc
  hmm/word_lattice.cc
  hmm/recognition_labels.cc
  hmm/forced_alignment.cc USES io PUBLIC Threads::Threads)

# tree: decision trees, state clustering and the HHEd edit commands
glossa_library(tree SOURCES
  tree/decision_tree.cc
  tree/cluster.cc
  tree/hhed_script.cc
  tree/hhed_editor.cc
  tree/context.cc
  tree/htk_name_table.cc
  tree/hled_editor.cc USES hmm)

# gen: trajectory generation from models (MLPG, durations, global variance)
glossa_library(gen SOURCES
  gen/mlpg.cc
  gen/global_variance.cc
  gen/model_sequence.cc
  gen/model_system.cc
  gen/text_labels.cc
  gen/hts_voice.cc USES tree)

# audio: sound files (libsndfile), audio-rate conversion (libsamplerate), HTK's MFCCs (FFTW)
glossa_library(audio SOURCES
  audio/sound_file.cc
  audio/mfcc.cc
  audio/speech_analysis.cc USES io PRIVATE PkgConfig::SNDFILE PkgConfig::SAMPLERATE PkgConfig::FFTW3)

# mesh: contours, meshes, key vertices, the deformable tongue (CGAL and Eigen inside it; OpenMesh
# for the frames' subdivision and normals). The headers that show CGAL's mesh type
# (surface_mesh.h and those that include it) come with glossa_mesh_cgal, which adds CGAL.
if(GLOSSA_WITH_MESH)
  glossa_library(mesh SOURCES
    mesh/contour_stack.cc
    mesh/surface_mesh.cc
    mesh/polygon_soup.cc
    mesh/loft.cc
    mesh/mesh_check.cc
    mesh/slicing.cc
    mesh/key_fitting.cc
    mesh/key_vertices.cc
    mesh/key_placement.cc
    mesh/mesh_arrays.cc
    mesh/remesh.cc
    mesh/tongue_mesh.cc
    mesh/deformation.cc
    mesh/key_handles.cc
    mesh/bending_rows.cc
    mesh/linear_deformation.cc
    mesh/volume_newton.cc
    mesh/plain_deformation.cc
    mesh/volume_sums.cc
    mesh/ldlt_sweep.cc
    mesh/registration.cc
    mesh/frame_mesh.cc
    mesh/animation.cc USES io PRIVATE CGAL::CGAL Eigen3::Eigen OpenMeshCore OpenMeshTools)
  add_library(glossa_mesh_cgal INTERFACE)
  target_link_libraries(glossa_mesh_cgal INTERFACE glossa_mesh_shared CGAL::CGAL)
  add_library(glossa_mesh_cgal_static INTERFACE)
  target_link_libraries(glossa_mesh_cgal_static INTERFACE glossa_mesh CGAL::CGAL)
  set_target_properties(glossa_mesh_cgal PROPERTIES EXPORT_NAME mesh_cgal)
  set_target_properties(glossa_mesh_cgal_static PROPERTIES EXPORT_NAME mesh_cgal_static)
  set_property(GLOBAL APPEND PROPERTY GLOSSA_LIBRARIES glossa_mesh_cgal glossa_mesh_cgal_static)
  # OpenMesh's headers are not written for this project's warning flags.
  set_source_files_properties(mesh/frame_mesh.cc PROPERTIES COMPILE_OPTIONS "-Wno-conversion;-Wno-shadow;-Wno-pedantic")
  # The volume sums and the factor's sweep give the same bits on every instruction set: no fused
  # multiply-adds (GCC contracts them in C++ even under -std=c++20). See mesh/lanes.h.
  set_source_files_properties(mesh/volume_sums.cc mesh/ldlt_sweep.cc PROPERTIES COMPILE_OPTIONS "-ffp-contract=off;-Wno-psabi")
  # CGAL 5.5's heat method swaps a sparse matrix whose default constructor leaves its bool flag
  # unset (Eigen_sparse_matrix.h): UBSan's bool check fires inside CGAL, on a value then overwritten.
  if(GLOSSA_SANITIZE OR GLOSSA_FUZZ)
    set_source_files_properties(mesh/key_handles.cc PROPERTIES COMPILE_OPTIONS "-fno-sanitize=bool")
  endif()
endif()

# synth: the virtual speaker — its articulation (emasynth) and its voice (libespeak-ng)
if(GLOSSA_WITH_SPEAKER)
  glossa_library(synth SOURCES
    synth/random_stream.cc
    synth/articulation.cc
    synth/sensor_synthesis.cc
    synth/pinyin_speaker.cc USES io audio PRIVATE PkgConfig::ESPEAK)
endif()

# cli: what the programs share and nobody else needs (CLI11 runs, HTK batches, the training
# switches); not installed. Not in the fuzz build, which stops at the libraries.
if(GLOSSA_PROGRAMS AND NOT GLOSSA_FUZZ)
  add_library(glossa_cli STATIC cli/cli.cc cli/file_batch.cc cli/train_options.cc)
  target_include_directories(glossa_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(glossa_cli PUBLIC glossa_hmm CLI11::CLI11)
endif()
