scene_lib = static_library('ctscene', 'scene.c',
  dependencies : [cornertrack_internal_dep, libm])
scene_dep = declare_dependency(link_with : scene_lib,
  include_directories : include_directories('.'),
  dependencies : [cornertrack_internal_dep])

lib_tests = {
  'autoinit' : ['test-autoinit.c'],
  'detect' : ['test-detect.c'],
  'detections' : ['test-detections.c'],
  'klt' : ['test-klt.c'],
  'math' : ['test-math.c'],
  'proposal' : ['test-proposal.c'],
  'recover' : ['test-recover.c'],
  'scenes' : ['test-scenes.c'],
  'threads' : ['test-threads.c'],
  'tracker' : ['test-tracker.c'],
}

# Without sanitizers: they replace malloc themselves.
if get_option('b_sanitize') == 'none'
  wraps = []
  foreach f : ['malloc', 'calloc', 'realloc', '_Znwm']
    wraps += '-Wl,--wrap=' + f
  endforeach
  test('alloc', executable('test-alloc', 'test-alloc.c',
      dependencies : [scene_dep, check_dep, libm], link_args : wraps),
    suite : 'lib', timeout : 120)
endif

foreach name, srcs : lib_tests
  exe = executable('test-' + name, srcs,
    dependencies : [scene_dep, check_dep, libm])
  test(name, exe, suite : 'lib', timeout : 300)
endforeach

bench_tracker = executable('bench-tracker', 'bench-tracker.c',
  dependencies : [scene_dep, libm])
benchmark('tracker', bench_tracker, timeout : 1800)

bench_soak = executable('bench-soak', 'bench-soak.c',
  dependencies : [scene_dep, libm])
benchmark('soak', bench_soak, timeout : 3600)

bench_search = executable('bench-search', 'bench-search.c',
  dependencies : [scene_dep, libm])
benchmark('search', bench_search, timeout : 600)

bench_klt = executable('bench-klt', 'bench-klt.cpp',
  dependencies : [scene_dep, opencv_dep])
benchmark('klt', bench_klt, timeout : 1800)

bench_frame = executable('bench-frame', 'bench-frame.cpp',
  dependencies : [scene_dep, opencv_dep])
benchmark('frame', bench_frame, timeout : 600)

gstcheck_dep = dependency('gstreamer-check-1.0', version : gst_req,
  required : false)
if build_plugin and gstcheck_dep.found()
  test('element', executable('test-element', 'test-element.c',
      dependencies : [scene_dep, gstcheck_dep, gstvideo_dep, libm]),
    env : plugin_test_env, suite : 'plugin', depends : gstcornertrack,
    timeout : 300)
  test('detect-element', executable('test-detect-element',
      'test-detect-element.c',
      dependencies : [scene_dep, gstcheck_dep, gstvideo_dep, libm]),
    env : plugin_test_env, suite : 'plugin', depends : gstcornertrack,
    timeout : 300)
  test('element-input', executable('test-element-input',
      'test-element-input.c',
      dependencies : [scene_dep, gstcheck_dep, gstvideo_dep, libm]),
    env : plugin_test_env, suite : 'plugin', depends : gstcornertrack,
    timeout : 300)
endif

subdir('fuzz')

bench_params = executable('bench-params', 'bench-params.c',
  dependencies : [scene_dep, libm])
benchmark('params', bench_params, timeout : 1800)

if build_plugin
  test('eval-cli', find_program('python3'),
    args : [meson.current_source_dir() / 'test-eval-cli.py',
      cornertrack_eval.full_path(),
      meson.project_source_root() / 'data' / 'pets09-s2l1-first200.avi',
      meson.current_build_dir() / 'eval-cli'],
    env : plugin_test_env, suite : 'plugin',
    depends : [cornertrack_eval, gstcornertrack], timeout : 300)
endif

# Speed beside the library's: whole pipelines, several at once, and the
# element on the real multi-target sequences (skipped without them).
if build_plugin
  benchmark('streams', find_program('sh'),
    args : [meson.project_source_root() / 'scripts' / 'bench-streams.sh'],
    env : ['CT_EVAL=' + cornertrack_eval.full_path(),
      'CT_PLUGINS=' + plugin_build_dir],
    depends : [cornertrack_eval, gstcornertrack], timeout : 1800)
endif

# Real sequences from ../shared/data (the test skips without it), scored in
# the venv scripts/setup.sh makes before it configures the build.
venv_python = find_program(meson.project_build_root() / 'venv' / 'bin' / 'python',
  required : false)
if build_plugin and venv_python.found()
  test('accuracy', venv_python,
    args : [meson.current_source_dir() / 'accuracy.py',
      cornertrack_eval.full_path(), plugin_build_dir,
      meson.current_build_dir() / 'accuracy'],
    env : ['CT_DATA=' + meson.project_source_root() / '..' / 'shared' / 'data'],
    suite : 'accuracy', depends : [cornertrack_eval, gstcornertrack],
    timeout : 600)
  eval_path = cornertrack_eval.full_path()
  benchmark('element', venv_python,
    args : [meson.project_source_root() / 'scripts' / 'bench_element.py',
      '--run', '1 thread', eval_path, plugin_build_dir, '1',
      '--run', '2 threads', eval_path, plugin_build_dir, '2', '--detect'],
    env : ['CT_DATA=' + meson.project_source_root() / '..' / 'shared' / 'data'],
    depends : [cornertrack_eval, gstcornertrack], timeout : 1800)
elif build_plugin
  message('no build/venv: the accuracy suite needs scripts/setup.sh')
endif
