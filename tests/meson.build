scene_lib = static_library('ctscene', 'scene.c',
  dependencies : [cornertrack_internal_dep, libm])
scene_dep = declare_dependency(link_with : scene_lib,
  include_directories : include_directories('.'),
  dependencies : [cornertrack_internal_dep])

lib_tests = {
  'klt' : ['test-klt.c'],
  'math' : ['test-math.c'],
  'proposal' : ['test-proposal.c'],
  'scenes' : ['test-scenes.c'],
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

bench_klt = executable('bench-klt', 'bench-klt.cpp',
  dependencies : [scene_dep, opencv_dep])
benchmark('klt', bench_klt, timeout : 1800)
