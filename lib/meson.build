ct_public_headers = files(
  'cornertrack.h',
  'ct-error.h',
  'ct-image.h',
  'ct-params.h',
  'ct-rng.h',
  'ct-tracker.h',
)

ct_sources = files(
  'ct-colour.c',
  'ct-meanshift.c',
  'ct-error.c',
  'ct-estimate.c',
  'ct-frame.c',
  'ct-init.c',
  'ct-params.c',
  'ct-proposal.c',
  'ct-rng.c',
  'ct-shape.c',
  'ct-target.c',
  'ct-tracker.c',
  'klt/ct-klt.cpp',
)

ct_inc = include_directories('.', 'klt')

# The tests reach the internals through this static build of the same code;
# the shared library exports only the public API (cornertrack.map).
ct_core = static_library('cornertrack-core', ct_sources,
  include_directories : ct_inc,
  dependencies : [opencv_dep, libm],
  pic : true)

ct_map = meson.current_source_dir() / 'cornertrack.map'
libcornertrack = library('cornertrack',
  link_whole : ct_core,
  link_args : ['-Wl,--version-script=' + ct_map],
  link_depends : 'cornertrack.map',
  dependencies : [opencv_dep, libm],
  version : meson.project_version(),
  install : true)

install_headers(ct_public_headers, subdir : 'cornertrack')
install_headers('klt/ct-klt.h', subdir : 'cornertrack/klt')

cornertrack_dep = declare_dependency(
  link_with : libcornertrack,
  include_directories : ct_inc,
  dependencies : [libm])

pkg = import('pkgconfig')
pkg.generate(libcornertrack,
  name : 'cornertrack',
  description : 'Corner-based particle filter multi-target tracker',
  subdirs : 'cornertrack')

cornertrack_internal_dep = declare_dependency(
  link_with : ct_core,
  include_directories : ct_inc,
  dependencies : [opencv_dep, libm])
