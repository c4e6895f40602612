// tumorvis: the command-line face of Tumorvis. One subcommand per file (Command*.cpp).
#include "Arguments.h"
#include "Commands.h"

#include "Core/Error.h"
#include "Core/ErrorText.h"
#include "Core/Resources.h"

#include <cstdio>
#include <cstring>
#include <exception>
#include <string>

namespace {
using tv::oneLine;
using tv::withoutSourceLocation;

const char* kUsage =
    "usage: tumorvis COMMAND [ARGS]\n"
    "\n"
    "Compare brain-tumor segmentations of T1, T2 and PET at two time points.\n"
    "\n"
    "commands:\n"
    "  info PATH [--json]                         series in a DICOM file/folder or NIfTI file:\n"
    "                                             modality, geometry (LPS), pixel type, range, warnings\n"
    "  convert PATH [--series UID] [--suv] -o OUT.nii.gz\n"
    "                                             one series to NIfTI (--suv: PET in SUVbw)\n"
    "  sample-data OUTDIR [--t1 CH2.nii.gz] [--seed N]\n"
    "                                             write the two-time-point sample study (seed 0) or another patient\n"
    "  register --fixed F --moving M -o T.tfm [--resampled OUT.nii.gz] [--samples N] [--json]\n"
    "                                             rigid Mattes-MI registration; T maps fixed to moving points\n"
    "  index --study DIR [--transforms DIR] [--transforms-out DIR] -o INDEX.nii.gz\n"
    "  index --reference REF --t1 M [--t2 M --pet M --t1-2 M --t2-2 M --pet-2 M]\n"
    "        [--transform-t1 T.tfm ...] -o INDEX.nii.gz\n"
    "                                             tumor index (bits: T1,T2,PET at tp1; the same at tp2)\n"
    "  stats INDEX [--json]                       overlap regions (voxels, mL), totals, union, Dice\n"
    "  ellipsoids MASK_OR_INDEX [--region NAME] [--tolerance T] [--no-away-steps] [--json]\n"
    "                                             minimum-volume ellipsoid of every 26-connected component\n"
    "  skeleton MASK -o SKELETON.nii.gz [--json]  curve skeleton (topology-preserving thinning)\n"
    "  change --before M1 --after M2 [-o VECTORS.json] [--json]\n"
    "  change --study DIR --region T1|T2|PET [--transforms DIR] [-o VECTORS.json] [--json]\n"
    "                                             surface change between time points (growth, shrinkage)\n"
    "  render --volume V [--tf FILE|PRESET] [--model MODEL] [--set KNOB=V,...] [--task TASK]\n"
    "         [--step MM] [--size WxH] [--view AZ,EL] [--zoom Z] [--light AZ,EL] [--ssao] [--depth-darkening]\n"
    "         [--contours] [--orbit N [--last]] [--threads N] [--early-termination A] [--no-skipping]\n"
    "         -o OUT.png [--json]                 CPU volume rendering; --view 0,0 looks at the face; MODEL:\n"
    "                                             none phong half-angle directional-occlusion\n"
    "                                             multidirectional-occlusion shadow-volume spherical-harmonics\n"
    "                                             ambient-occlusion sh-materials auto\n"
    "  compare --study DIR [--transforms DIR] [--size N] [--timepoint 1|2] [--lens X,Y,Z,R]\n"
    "          [--change-region T1|T2|PET] [--change-arrows] [--change-skeleton] [--change-height-map F]\n"
    "          -o PREFIX [--json]                 the TumorComparison views headless: TCV, TIC, axial, coronal,\n"
    "                                             sagittal and change-closeup PNGs, the ring diagram's regions\n"
    "                                             and the surface change (default: the mask that changed most)\n"
    "  slice --volume V [--overlay INDEX] [--timepoint 1|2] [--plane axial|coronal|sagittal] [--position X,Y,Z]\n"
    "        [--window W,L] [--size N] [--nearest] [--no-annotations] -o OUT.png [--json]\n"
    "                                             a 2D view along the patient axes (radiological), labelled;\n"
    "                                             JSON: corners in LPS, pixel spacing, value range\n"
    "  study import DIR|--from-pacs STUDY_UID [PACS options] [--cache DIR] -o STUDY [--role UID=T1|T2|PET|none ...] [--mask UID=MASK.nii.gz ...]\n"
    "        [--segment UID=N|LABEL ...] [--patient ID] [--reference-date YYYYMMDD] [--followup-date YYYYMMDD] [--json]\n"
    "                                             an archive folder of DICOM files to a study folder (study.json)\n"
    "  seg import SEG_OR_RTSTRUCT.dcm --reference SERIES_DIR [--segment N|LABEL] -o MASK.nii.gz\n"
    "                                             one segment (SEG) or ROI (RTSTRUCT) as a mask on the series' grid\n"
    "  seg export INDEX.nii.gz --reference SERIES_DIR [--timepoint 1|2] [--regions] -o SEG.dcm\n"
    "                                             a time point's masks (or the 7 overlap regions) as DICOM SEG\n"
    "  pacs echo|find|get|store --host H --port P --called-aet AET [--calling-aet TUMORVIS] [--timeout S] ...\n"
    "       find [--patient ID] [--name PATTERN] [--date FROM-TO] [--modality MR|PT] [--study UID] [--json]\n"
    "       get --study UID [--series UID] -o DIR [--move-to AET --listen PORT] [--json]\n"
    "       store FILE_OR_DIR... [--json]         C-ECHO, C-FIND, C-GET (or C-MOVE), C-STORE (DCMTK DcmSCU)\n"
    "  bench accuracy [--volume V] [--size N] [--models M,...] [--truth] [--csv F] [--plot F.png] [--json]\n"
    "                                             error against a converged reference and time, per model and knob\n"
    "  bench registration --study DIR [--elastix] [--json]\n"
    "                                             TRE and time of every series against truth.json\n"
    "\n"
    "options:\n"
    "  --help, -h      this text\n"
    "  --version       the version\n"
    "\n"
    "exit status: 0 success, 2 bad input or usage, 1 internal error, 130 cancelled\n";

} // namespace

int main(int argc, char** argv) {
  if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h") || !std::strcmp(argv[1], "help")) {
    std::fputs(kUsage, argc < 2 ? stderr : stdout);
    return argc < 2 ? 2 : 0;
  }
  if (!std::strcmp(argv[1], "--version")) {
    std::printf("tumorvis %s\nresources: %s\n", TUMORVIS_VERSION, tv::resourcesFolder().c_str());
    return 0;
  }
  const std::string command = argv[1];
  for (int i = 2; i < argc; ++i)
    if (!std::strcmp(argv[i], "--help") || !std::strcmp(argv[i], "-h")) {
      std::fputs(kUsage, stdout);
      return 0;
    }
  try {
    if (command == "info") return tv::cli::runInfo(argc, argv);
    if (command == "convert") return tv::cli::runConvert(argc, argv);
    if (command == "sample-data") return tv::cli::runSampleData(argc, argv);
    if (command == "register") return tv::cli::runRegister(argc, argv);
    if (command == "bench") return tv::cli::runBench(argc, argv);
    if (command == "index") return tv::cli::runIndex(argc, argv);
    if (command == "stats") return tv::cli::runStats(argc, argv);
    if (command == "compare") return tv::cli::runCompare(argc, argv);
    if (command == "ellipsoids") return tv::cli::runEllipsoids(argc, argv);
    if (command == "render") return tv::cli::runRender(argc, argv);
    if (command == "slice") return tv::cli::runSlice(argc, argv);
    if (command == "skeleton") return tv::cli::runSkeleton(argc, argv);
    if (command == "change") return tv::cli::runChange(argc, argv);
    if (command == "study") return tv::cli::runStudy(argc, argv);
    if (command == "seg") return tv::cli::runSeg(argc, argv);
    if (command == "pacs") return tv::cli::runPacs(argc, argv);
    throw tv::cli::UsageError{"unknown command '" + command + "'"};
  } catch (const tv::cli::UsageError& e) {
    std::fprintf(stderr, "tumorvis: %s (see tumorvis --help)\n", oneLine(e.message).c_str());
    return 2;
  } catch (const tv::InputError& e) {
    std::fprintf(stderr, "tumorvis: error: %s\n", oneLine(withoutSourceLocation(e.what())).c_str());
    return 2;
  } catch (const tv::cli::CancelledKeeping& e) {
    std::fprintf(stderr, "\ntumorvis: cancelled; %s\n", oneLine(e.kept).c_str());
    return 130;
  } catch (const tv::Cancelled&) {
    std::fprintf(stderr, "\ntumorvis: cancelled; no output written\n");
    return 130;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "tumorvis: error: out of memory\n");
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "tumorvis: internal error: %s\n", oneLine(withoutSourceLocation(e.what())).c_str());
    return 1;
  }
}
