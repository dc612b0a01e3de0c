# Generated properties (label: property), one test binary per unit under test.
# Each binary replays regressions/<unit>.txt before its generated cases; see
# README.md for the list of laws, their tolerances and what they cannot catch.
#
# The generators and the harness are header-only and reached by relative
# includes, and the helper links the toolkit, so the mutation suite relinks
# these same objects against each mutant toolkit.
transforms_add_property_test(properties_quaternion quaternion_properties.cc)
transforms_add_property_test(properties_vector vector_properties.cc)
transforms_add_property_test(properties_rotation rotation_properties.cc)
transforms_add_property_test(properties_lie lie_properties.cc)
transforms_add_property_test(properties_kinematics kinematics_properties.cc)
transforms_add_property_test(properties_frame frame_properties.cc)

# The generators' own checks: what they draw, how they shrink, how they print.
transforms_add_property_test(properties_generators generators_test.cc)
