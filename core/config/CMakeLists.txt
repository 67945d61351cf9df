# opspace_config: the input side (bounded reader, robot description files in YAML and URDF,
# scenarios, plugin params blocks, goals, names, JSON writer), on opspace_plugin. Not part of the
# installed SDK.
opspace_add_layer(config PUBLIC_LIBS opspace_plugin yaml-cpp PRIVATE_LIBS urdfdom::urdfdom_model)
