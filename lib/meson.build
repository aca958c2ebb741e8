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

libcornertrack = library('cornertrack', ct_sources,
  include_directories : ct_inc,
  dependencies : [opencv_dep, libm],
  gnu_symbol_visibility : 'default',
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
