# The sh-materials model (thesis chapter 5): its sources join tv_logic, and the generator of
# the procedural light probes (run by hand; its PNGs are committed in Resources/LightProbes/).
set(TV_SHMATERIALS_DIR ${CMAKE_CURRENT_LIST_DIR})
target_sources(tv_logic PRIVATE
  ${TV_SHMATERIALS_DIR}/LightProbe.cpp
  ${TV_SHMATERIALS_DIR}/ProbeImage.cpp
  ${TV_SHMATERIALS_DIR}/RgbeImage.cpp
  ${TV_SHMATERIALS_DIR}/Material.cpp
  ${TV_SHMATERIALS_DIR}/CoefficientVolumes.cpp
  ${TV_SHMATERIALS_DIR}/Scattering.cpp
  ${TV_SHMATERIALS_DIR}/ShMaterialsShading.cpp
  # Its brute-force reference sits with the others (Rendering/Reference) but is listed here.
  ${TV_SHMATERIALS_DIR}/../../Reference/ShMaterialsReference.cpp
)
add_executable(tv_make_light_probes ${TV_SHMATERIALS_DIR}/MakeLightProbes.cpp)
target_link_libraries(tv_make_light_probes PRIVATE tv_logic)
