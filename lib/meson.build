# The C++ over OpenCV: the KLT shim, the motion detector and the ORB
# keypoints of keypoint recovery, each behind a C API.
add_languages('cpp', native : false)
cxx = meson.get_compiler('cpp')

# Debian ships opencv4.pc only with the libopencv-dev metapackage, which pulls
# in twenty modules we do not use; the four we need are found directly
# (video holds both the optical flow and the background subtractor;
# features2d, whose library video's already depends on, holds ORB).
opencv_dep = dependency('opencv4', version : '>= 4.6', required : false)
if not opencv_dep.found()
  opencv_inc = '/usr/include/opencv4'
  if not cxx.has_header('opencv2/video/tracking.hpp', args : ['-I' + opencv_inc])
    error('OpenCV 4 headers not found: install libopencv-video-dev')
  endif
  opencv_dep = declare_dependency(
    compile_args : ['-I' + opencv_inc],
    dependencies : [
      cxx.find_library('opencv_core'),
      cxx.find_library('opencv_imgproc'),
      cxx.find_library('opencv_video'),
      cxx.find_library('opencv_features2d'),
    ])
endif

ct_public_headers = files(
  'include/cornertrack/cornertrack.h',
  'include/cornertrack/ct-box.h',
  'include/cornertrack/ct-detect.h',
  'include/cornertrack/ct-error.h',
  'include/cornertrack/ct-image.h',
  'include/cornertrack/ct-klt.h',
  'include/cornertrack/ct-params.h',
  'include/cornertrack/ct-rng.h',
  'include/cornertrack/ct-tracker.h',
)

# The targets' filter steps run on a pool of POSIX threads (ct-pool.c).
threads_dep = dependency('threads')

ct_sources = files(
  'ct-associate.c',
  'ct-autoinit.c',
  'ct-box.c',
  'ct-camera.c',
  'ct-colour.c',
  'ct-assign.c',
  'ct-colour-search.c',
  'ct-detections.c',
  'ct-error.c',
  'ct-estimate.c',
  'ct-follow.c',
  'ct-frame.c',
  'ct-ground.c',
  'ct-init.c',
  'ct-meanshift.c',
  'ct-moving.c',
  'ct-params.c',
  'ct-particle-colour.c',
  'ct-particles.c',
  'ct-pool.c',
  'ct-proposal.c',
  'ct-keymodel.c',
  'ct-recover.c',
  'ct-reid.c',
  'ct-rng.c',
  'ct-shape.c',
  'ct-sort.c',
  'ct-target.c',
  'ct-tracker.c',
  'klt/ct-klt.cpp',
  'detect/ct-detect.cpp',
  'detect/ct-groups.cpp',
  'detect/ct-heights.cpp',
  'keypoints/ct-orb.cpp',
)

# Users of the library see the public headers only, both as
# <cornertrack/cornertrack.h> and as "cornertrack.h".
ct_public_inc = include_directories('include', 'include/cornertrack')
ct_private_inc = include_directories('.')

# The tests reach the internals through this static build of the same code;
# the shared library exports only the public API (cornertrack.map).
ct_core = static_library('cornertrack-core', ct_sources,
  include_directories : [ct_public_inc, ct_private_inc],
  dependencies : [opencv_dep, libm, threads_dep],
  pic : true)

ct_map = meson.current_source_dir() / 'cornertrack.map'
libcornertrack = library('cornertrack',
  link_whole : ct_core,
  link_args : ['-Wl,--version-script=' + ct_map],
  link_depends : 'cornertrack.map',
  dependencies : [opencv_dep, libm, threads_dep],
  version : meson.project_version(),
  install : true)

install_headers(ct_public_headers, subdir : 'cornertrack')

cornertrack_dep = declare_dependency(
  link_with : libcornertrack,
  include_directories : ct_public_inc,
  dependencies : [libm, threads_dep])

pkg = import('pkgconfig')
pkg.generate(libcornertrack,
  name : 'cornertrack',
  description : 'Corner-based particle filter multi-target tracker',
  subdirs : 'cornertrack')

cornertrack_internal_dep = declare_dependency(
  link_with : ct_core,
  include_directories : [ct_public_inc, ct_private_inc],
  dependencies : [opencv_dep, libm, threads_dep])
