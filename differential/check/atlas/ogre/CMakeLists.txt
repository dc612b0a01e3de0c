# OGRE 1.12 (libogre-1.12-dev): its CMake package gives the imported target
# OgreMain, which carries the include directory /usr/include/OGRE.
find_package(OGRE 1.12 CONFIG REQUIRED)
transforms_atlas_adapter(ogre SOURCES adapter.cc LIBRARIES OgreMain MISTAKES rotation_to_reversed degree_angle)

# No weakness test: the float build hides everything below single rounding,
# and the checker found nothing beyond it.
