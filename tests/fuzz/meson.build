# Fuzz targets in libFuzzer's form. By default each is linked with
# replay.c and its corpus is replayed, with random inputs, as a test; with
# -Dlibfuzzer=true (clang) they are libFuzzer binaries for long runs
# (README, "Fuzzing").
fuzz_targets = {
  'targets' : {
    'sources' : ['fuzz-targets.c', meson.project_source_root() / 'plugin' / 'gstcornertrackboxes.c'],
    'deps' : [cornertrack_internal_dep, gst_dep],
    'inc' : include_directories('../../plugin'),
    'suite' : 'plugin',
    'random' : '20000',
    'plugin' : true,
  },
  'init' : {
    'sources' : ['fuzz-init.c', meson.project_source_root() / 'tools' / 'ct-eval-init.c'],
    'deps' : [cornertrack_internal_dep, glib_dep, libm],
    'inc' : include_directories('../../tools'),
    'suite' : 'plugin',
    'random' : '5000',
    'plugin' : true,
  },
  'process' : {
    'sources' : ['fuzz-process.c'],
    'deps' : [cornertrack_internal_dep, libm],
    'inc' : include_directories('.'),
    'suite' : 'lib',
    'random' : '3000',
    'plugin' : false,
  },
}

foreach name, t : fuzz_targets
  # The parsers fuzzed with the plugin's and the tool's code need GStreamer.
  if t['plugin'] and not build_plugin
    continue
  endif
  if get_option('libfuzzer')
    executable('fuzz-' + name, t['sources'],
      include_directories : t['inc'], dependencies : t['deps'],
      c_args : ['-fsanitize=fuzzer'], link_args : ['-fsanitize=fuzzer'])
  else
    exe = executable('fuzz-' + name, t['sources'] + ['replay.c'],
      include_directories : t['inc'], dependencies : t['deps'])
    test('fuzz-' + name, exe,
      args : ['--random', t['random'], meson.current_source_dir() / 'corpus' / name],
      suite : t['suite'], timeout : 300)
  endif
endforeach
