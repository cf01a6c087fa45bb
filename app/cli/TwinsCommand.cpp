// twins --thesis DIR --shear SPLIT.csv --out DIR: the synthetic twins of the thesis's Ch. III data sets
// (core/synth/ThesisTwins). Writes models/setNN.json, setNN.csv, setNN.truth.json, twins.csv and the
// project twins.dmproj.

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>

#include "CliCommands.h"
#include "project/ProjectFile.h"
#include "record/RecordWriter.h"
#include "synth/RecordGenerator.h"
#include "synth/ThesisTwins.h"
#include "units/Units.h"

namespace dm::cli {

namespace {
struct TwinsOptions {
  std::string thesis = "data/thesis";
  std::string shear = "data/twins/shear_split.csv";
  std::string out = "data/twins";
};

std::string fileStem(const std::string& dataSet) { return dataSet.size() < 2 ? "set0" + dataSet : "set" + dataSet; }

std::string fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}
}  // namespace

void registerTwins(CLI::App& app) {
  auto opts = std::make_shared<TwinsOptions>();
  CLI::App* cmd = app.add_subcommand("twins", "Generate the synthetic twins of the thesis's Ch. III data sets");
  cmd->add_option("--thesis", opts->thesis, "folder with table_3_1.csv, table_3_3.csv, table_4_1.csv");
  cmd->add_option("--shear", opts->shear, "shear split per data set (data_set, pile_name, e1..e10, basis)");
  cmd->add_option("--out", opts->out, "output folder");
  cmd->callback([opts]() {
    const std::vector<TwinSpec> specs = ThesisTwins::readSpecs(opts->thesis, opts->shear);
    std::filesystem::create_directories(std::filesystem::path(opts->out) / "models");
    Project project;
    project.name = "Thesis Ch. III twins";
    project.units = units::System::US;
    project.notes = "Synthetic twins of the thesis's data sets 3 and 5-24 (data/twins/README.md).";
    std::ostringstream table;
    table << "# The thesis twins (data/twins/README.md): generator truth next to the Table 3.3 values.\n"
             "# Written by deltamatch-cli twins; do not edit.\n"
             "data_set,pile_name,hammer,length_ft,area_in2,R_o_kip,S_p_kip,toe_kip,max_D_table_kip,"
             "max_D_twin_kip,damping_scale,impact_velocity_ftps,set_in\n";
    for (const TwinSpec& spec : specs) {
      const TwinBuild b = ThesisTwins::build(spec);
      const std::string stem = fileStem(spec.dataSet);
      const std::string modelPath = opts->out + "/models/" + stem + ".json";
      writeFileAtomically(modelPath, b.model.toJson().dump(2) + "\n");
      // Generate from the written file, exactly as `simulate` does, so data/twins/generate.sh and
      // `simulate models/setNN.json` reproduce the records byte for byte.
      const SynthResult r = RecordGenerator(SynthModel::fromFile(modelPath)).generate();
      RecordWriter(r.record.sourceUnits).writeFile(r.record, opts->out + "/" + stem + ".csv");
      r.truth.writeFile(opts->out + "/" + stem + ".truth.json");
      ProjectBlow blow;
      blow.recordPath = opts->out + "/" + stem + ".csv";
      blow.record = r.record;
      blow.notes = "data set " + spec.dataSet + ", " + spec.pileName + ": " + spec.shearBasis;
      project.blows.push_back(std::move(blow));
      table << spec.dataSet << ',' << spec.pileName << ',' << spec.hammer << ',' << fixed(spec.length_m / units::ft, 1)
            << ',' << fixed(spec.area_m2 / units::in2, 2) << ',' << fixed(r.truth.capacity_N() / units::kip, 1) << ','
            << fixed(r.truth.precompression_N / units::kip, 1) << ',' << fixed(r.truth.toeUltimate_N / units::kip, 1)
            << ',' << fixed(spec.maxDamping_N / units::kip, 1) << ',' << fixed(r.truth.maxDamping_N / units::kip, 1)
            << ',' << fixed(b.dampingScale, 3) << ',' << fixed(b.model.hammer.impactVelocity_mps / units::ft, 2) << ','
            << fixed(r.truth.finalTopDisplacement_m / units::inch, 3) << '\n';
      std::cout << stem << ": " << spec.pileName << ", R_o " << fixed(r.truth.capacity_N() / units::kip, 1)
                << " kip, max D " << fixed(r.truth.maxDamping_N / units::kip, 1) << " kip (table "
                << fixed(spec.maxDamping_N / units::kip, 1) << ")\n";
    }
    writeFileAtomically(opts->out + "/twins.csv", table.str());
    // The records sit next to the project, so it does not embed copies.
    ProjectFile::write(project, opts->out + "/twins.dmproj", false);
  });
}

}  // namespace dm::cli
