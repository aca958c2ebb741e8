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
}

foreach name, srcs : lib_tests
  exe = executable('test-' + name, srcs,
    dependencies : [scene_dep, check_dep, libm])
  test(name, exe, suite : 'lib', timeout : 300)
endforeach
