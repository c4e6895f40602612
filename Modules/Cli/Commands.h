#pragma once
/// One function per subcommand; each returns the process exit code and throws
/// tv::InputError / UsageError for bad input (exit 2).
namespace tv::cli {
int runInfo(int argc, char** argv);
int runConvert(int argc, char** argv);
int runSampleData(int argc, char** argv);
int runRegister(int argc, char** argv);
int runBench(int argc, char** argv);
int runIndex(int argc, char** argv);
int runStats(int argc, char** argv);
int runEllipsoids(int argc, char** argv);
int runRender(int argc, char** argv);
int runSkeleton(int argc, char** argv);
int runChange(int argc, char** argv);
int runCompare(int argc, char** argv);
int runSlice(int argc, char** argv);
int runStudy(int argc, char** argv);
int runSeg(int argc, char** argv);
int runPacs(int argc, char** argv);
} // namespace tv::cli
