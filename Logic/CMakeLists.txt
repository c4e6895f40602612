# tv_logic: everything that computes. No Qt (checked by tv_check_logic_qt_free), no VTK
# (checked in the top-level CMakeLists.txt): PNG goes through ITK's PNGImageIO.
add_library(tv_logic STATIC
  Core/ErrorText.cpp
  Core/Geometry.cpp
  Core/GeometryValidation.cpp
  Core/MaskedVolume.cpp
  Core/MemoryLimits.cpp
  Core/PendingFile.cpp
  Core/PendingFolder.cpp
  Core/Resampling.cpp
  Core/VoxelBox.cpp
  Core/RigidTransform.cpp
  IO/DicomAcquisition.cpp
  IO/DicomAttributes.cpp
  IO/DicomCodecs.cpp
  IO/DicomSegReader.cpp
  IO/DicomSegWriter.cpp
  IO/DicomSeriesScanner.cpp
  IO/DicomSeriesWriter.cpp
  IO/DicomUid.cpp
  IO/DicomVolumeReader.cpp
  IO/NiftiHeaderCheck.cpp
  IO/NiftiIO.cpp
  IO/PetSuv.cpp
  IO/PngIO.cpp
  IO/SeriesRole.cpp
  IO/StudyImport.cpp
  IO/RtStructReader.cpp
  IO/SegmentationInspect.cpp
  IO/SlicePlacement.cpp
  IO/StudyManifest.cpp
  IO/TumorIndexSeg.cpp
  IO/VolumeSource.cpp
  IO/VoxelBuffer.cpp
  Pacs/PacsAssociation.cpp
  Pacs/PacsConnection.cpp
  Pacs/PacsMoveListener.cpp
  Pacs/PacsQuery.cpp
  Pacs/PacsRetrieve.cpp
  Pacs/PacsStore.cpp
  Pacs/StudyResultsStore.cpp
  Registration/RigidRegistration.cpp
  Lab/IlluminationLab.cpp
  Comparison/EllipsoidDiagramRenderer.cpp
  Comparison/OverlapTable.cpp
  Comparison/ChangeColourMap.cpp
  Comparison/RingDiagram.cpp
  Comparison/SliceImage.cpp
  Comparison/LinkedState.cpp
  Comparison/TumorViewRenderer.cpp
  Slicing/BitmapFont.cpp
  Slicing/DisplayVolume.cpp
  Slicing/PatientSlicer.cpp
  Slicing/SliceAnnotation.cpp
  Slicing/WindowPresets.cpp
  Bench/AccuracyBench.cpp
  Bench/AccuracyPlot.cpp
  Bench/AccuracyTruth.cpp
  Bench/RegistrationBench.cpp
  Tumor/Components.cpp
  Tumor/IndexRegions.cpp
  Tumor/CurveSkeleton.cpp
  Tumor/MinimumVolumeEllipsoid.cpp
  Tumor/OverlapStatistics.cpp
  Tumor/OverlapStatisticsJson.cpp
  Tumor/TumorIndex.cpp
  Tumor/StudyTumorIndex.cpp
  Tumor/SurfaceChange.cpp
  Rendering/AuxiliaryVolumes.cpp
  Rendering/Camera.cpp
  Rendering/FrameReport.cpp
  Rendering/FramingCamera.cpp
  Rendering/EffectGraph.cpp
  Rendering/RayCaster.cpp
  Rendering/ScreenSpace/ScreenSpacePasses.cpp
  Rendering/Illumination/AmbientOcclusion/LocalHistograms.cpp
  Rendering/Illumination/AmbientOcclusion/NeighbourhoodRuns.cpp
  Rendering/Illumination/Auto/AutoModel.cpp
  Rendering/Illumination/DirectionalOcclusion/DirectionalOcclusion.cpp
  Rendering/Illumination/HalfAngle/HalfAngle.cpp
  Rendering/Illumination/Knobs.cpp
  Rendering/Illumination/Models.cpp
  Rendering/Illumination/MultidirectionalOcclusion/MultidirectionalOcclusion.cpp
  Rendering/Illumination/ShadowVolume/LightVolume.cpp
  Rendering/Illumination/Slicing/SliceRenderer.cpp
  Rendering/Illumination/SphericalHarmonicLighting/ShVolume.cpp
  Rendering/Illumination/SphericalHarmonicLighting/VisibilityRays.cpp
  Rendering/Reference/ReferenceLighting.cpp
  Rendering/Reference/ReferenceRenderer.cpp
  Rendering/Reference/AnalyticScenes.cpp
  Rendering/Shading/BlinnPhong.cpp
  Rendering/Shading/NormalShading.cpp
  Rendering/SphericalHarmonics/SphericalHarmonics.cpp
  Rendering/TransferFunction.cpp
  Core/Resources.cpp
  Rendering/VolumeRenderer.cpp
)
# Each illumination model's descriptor (Rendering/Illumination/<Model>/Descriptor.cpp, listed in
# Illumination/Models.h): a new model's folder needs no line here.
file(GLOB tv_model_descriptors CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/Rendering/Illumination/*/Descriptor.cpp)
target_sources(tv_logic PRIVATE ${tv_model_descriptors})
target_include_directories(tv_logic PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
include(Rendering/Illumination/ShMaterials/ShMaterials.cmake)
target_include_directories(tv_logic SYSTEM PUBLIC ${ITK_INCLUDE_DIRS})
target_link_libraries(tv_logic PUBLIC ${ITK_LIBRARIES} DCMTK::dcmdata DCMTK::dcmnet DCMTK::dcmseg DCMTK::dcmfg DCMTK::dcmiod DCMTK::dcmrt DCMTK::dcmjpeg DCMTK::dcmjpls
  DCMTK::oflog DCMTK::ofstd glm::glm TBB::tbb nlohmann_json::nlohmann_json ${QHULL_R_LIBRARY} ZLIB::ZLIB ITKniftiio)
target_include_directories(tv_logic SYSTEM PRIVATE ${QHULL_INCLUDE_DIR})
# The source tree's presets: the fallback of Core/Resources.h (an installed tree has its own).
target_compile_definitions(tv_logic PRIVATE TUMORVIS_SOURCE_RESOURCES_DIR="${CMAKE_SOURCE_DIR}/Resources")
add_dependencies(tv_logic tv_check_logic_qt_free)

# tv_comparison: the TumorComparison module's logic and its change closeup, the one part of
# Logic that needs VTK (the change surface: vtkImageGaussianSmooth + vtkFlyingEdges3D, which
# ITK 5.2 lacks). Only its users link it (the CLI, tv_widgets, the Python module, the
# comparison tests and benchmarks), so everything else starts without VTK's libraries.
add_library(tv_comparison STATIC
  Comparison/ChangeCloseup.cpp
  Comparison/ChangeSurface.cpp
  Comparison/ChangeSurfaceCache.cpp
  Comparison/TumorComparison.cpp
)
target_link_libraries(tv_comparison PUBLIC tv_logic PRIVATE VTK::ImagingGeneral VTK::FiltersCore VTK::CommonDataModel VTK::CommonCore)
