// `lmguide objectives`, `lmguide plot` and `lmguide footprint` as a user runs them: the exit
// status (0 all met, 1 one failed, 2 input error), the messages that name file, line and column.
// gnuplot is not run here (plot is only driven to its input errors); tools_slow_tests renders.
#include "synthetic_run.hpp"

#include <lmg/tools/footprint.hpp>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

using namespace lmg::tools;

namespace {

/// A file of this test's own (ctest runs the tests in parallel processes).
std::string tmp(const std::string& name) {
    const testing::TestInfo* t = testing::UnitTest::GetInstance()->current_test_info();
    return testing::TempDir() + "lmg_" + t->test_suite_name() + "_" + t->name() + "_" + name;
}

void writeFile(const std::string& path, const std::string& text) {
    std::ofstream(path, std::ios::binary) << text;
}

std::string csvOf(const std::vector<TelemetryRow>& rows) {
    std::string s = telemetryHeader();
    for (const TelemetryRow& r : rows)
        s += telemetryRow(r);
    return s;
}

std::string lmguide(const std::string& args, int& rc) {
    const std::string out = tmp("cli_out.txt");
    const int status =
        std::system((std::string(LMG_LMGUIDE_EXE) + " " + args + " > " + out + " 2>&1").c_str());
    rc = WEXITSTATUS(status);
    std::ifstream in(out);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

/// The same with stdout and stderr apart.
std::string lmguideSplit(const std::string& args, int& rc, std::string& err) {
    const std::string out = tmp("cli_stdout.txt"), errf = tmp("cli_stderr.txt");
    const int status = std::system(
        (std::string(LMG_LMGUIDE_EXE) + " " + args + " > " + out + " 2> " + errf).c_str());
    rc = WEXITSTATUS(status);
    std::ifstream e(errf);
    err.assign(std::istreambuf_iterator<char>(e), {});
    std::ifstream in(out);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

} // namespace

TEST(ObjectivesCli, PassingRunExitsZero) {
    const std::string f = tmp("pass.csv");
    writeFile(f, csvOf(test::SyntheticRun{}.rows()));
    int rc = -1;
    const std::string out = lmguide("objectives --telemetry " + f, rc);
    EXPECT_EQ(rc, 0) << out;
    EXPECT_NE(out.find("3a        PASS  80.0 s"), std::string::npos) << out;
    EXPECT_NE(out.find("result            12 PASS, 0 FAIL, 1 INFO"), std::string::npos) << out;
}

TEST(ObjectivesCli, FailingRunExitsOneAndJsonSaysWhich) {
    test::SyntheticRun s;
    s.depression = [](double t) { return 3.75 + (t - 100) / 8; };
    const std::string f = tmp("fail.csv");
    writeFile(f, csvOf(s.rows()));
    const std::string ref = tmp("ref.csv");
    test::SyntheticRun r;
    r.deltaV = [](double t) { return 4950 + 10 * t; }; // 6950 at its terminus
    writeFile(ref, csvOf(r.rows()));
    int rc = -1;
    const std::string out = lmguide(
        "objectives --json --telemetry " + f + " --reference " + ref + " --dv-limit-fps 60", rc);
    EXPECT_EQ(rc, 1) << out;
    const auto j = nlohmann::json::parse(out);
    EXPECT_EQ(j["passed"], false);
    EXPECT_EQ(j["objectives"][2]["id"], "3d");
    EXPECT_EQ(j["objectives"][2]["verdict"], "FAIL");
    EXPECT_EQ(j["objectives"][2]["values"]["duration_s"], 10.0);
    EXPECT_EQ(j["objectives"][12]["id"], "1");
    EXPECT_EQ(j["objectives"][12]["verdict"], "PASS"); // 50 ft/s over, limit 60
    EXPECT_EQ(j["objectives"][12]["values"]["excess_fps"], 50.0);
    // The same reference given as the undesignated run's objectives JSON.
    const std::string refJson = tmp("ref.json");
    int rc2 = -1;
    writeFile(refJson, lmguide("objectives --json --telemetry " + ref, rc2));
    EXPECT_EQ(rc2, 0);
    const std::string out2 = lmguide("objectives --telemetry " + f + " --reference " + refJson, rc);
    EXPECT_EQ(rc, 1);
    EXPECT_NE(out2.find("the reference used 6950.0 ft/s"), std::string::npos) << out2;
}

TEST(ObjectivesCli, InputErrorsExitTwoNamingTheFileLineAndColumn) {
    int rc = -1;
    std::string out = lmguide("objectives --telemetry /no/such.csv", rc);
    EXPECT_EQ(rc, 2);
    EXPECT_NE(out.find("lmguide: /no/such.csv: cannot read the file"), std::string::npos) << out;

    // A column missing from the header.
    std::string csv = csvOf(test::SyntheticRun{}.rows());
    std::string noSlant = csv;
    {
        std::istringstream in(csv);
        std::ostringstream o;
        for (std::string l; std::getline(in, l);) {
            // slant_range_ft is the 21st column: drop it from every line.
            std::size_t b = 0;
            for (int i = 0; i < 20; ++i)
                b = l.find(',', b) + 1;
            const std::size_t e = l.find(',', b);
            o << l.substr(0, b) << l.substr(e + 1) << '\n';
        }
        noSlant = o.str();
    }
    const std::string f = tmp("noslant.csv");
    writeFile(f, noSlant);
    out = lmguide("objectives --telemetry " + f, rc);
    EXPECT_EQ(rc, 2);
    EXPECT_NE(out.find(f + ":1: missing column 'slant_range_ft' (needed for the design "
                           "objectives)"),
              std::string::npos)
        << out;

    // A bad number: line 5 (t = 6), altitude_ft in column 3.
    std::vector<TelemetryRow> rows = test::SyntheticRun{}.rows();
    csv = csvOf(rows);
    std::size_t p = 0;
    for (int i = 0; i < 4; ++i)
        p = csv.find('\n', p) + 1;
    const std::size_t b = csv.find(',', csv.find(',', p) + 1) + 1;
    csv.replace(b, csv.find(',', b) - b, "12O0.5");
    const std::string g = tmp("badnum.csv");
    writeFile(g, csv);
    out = lmguide("objectives --telemetry " + g, rc);
    EXPECT_EQ(rc, 2);
    EXPECT_NE(out.find(g + ":5:" + std::to_string(b - p + 1) +
                       ": column 'altitude_ft': '12O0.5' is not a number"),
              std::string::npos)
        << out;

    // A reference without the delta-v at its terminus.
    rows[100].deltaVUsedFps = std::nan("");
    const std::string h = tmp("nodv.csv");
    writeFile(h, csvOf(rows));
    const std::string ok = tmp("ok.csv");
    writeFile(ok, csvOf(test::SyntheticRun{}.rows()));
    out = lmguide("objectives --telemetry " + ok + " --reference " + h, rc);
    EXPECT_EQ(rc, 2);
    EXPECT_NE(out.find(h + ":102:"), std::string::npos) << out;
    EXPECT_NE(out.find("column 'delta_v_used_fps' is empty at the approach terminus"),
              std::string::npos)
        << out;

    out = lmguide("objectives --telemetry " + ok + " --reference " + ok + " --reference-dv-fps 3",
                  rc);
    EXPECT_EQ(rc, 2);
    EXPECT_NE(out.find("give one of --reference, --reference-dv-fps and --reference-mission"),
              std::string::npos)
        << out;
    out = lmguide("objectives --telemetry " + ok + " --reference-dv-fps 3 --reference-mission klumpp1968", rc);
    EXPECT_EQ(rc, 2);
    out = lmguide("objectives --telemetry " + ok + " --reference-mission nosuchmission", rc);
    EXPECT_EQ(rc, 2);
    EXPECT_NE(out.find("nosuchmission"), std::string::npos) << out;
    out = lmguide("objectives --telemetry " + ok + " --dv-limit-fps 3", rc);
    EXPECT_EQ(rc, 2);
    out = lmguide("objectives", rc); // --telemetry is required
    EXPECT_EQ(rc, 2);
    out = lmguide("objectives --telemetry " + ok + " --hover-rod-fps -1", rc);
    EXPECT_EQ(rc, 2);
}

TEST(PlotCli, InputErrorsExitTwo) {
    int rc = -1;
    std::string out = lmguide("plot --out " + tmp("figs"), rc);
    EXPECT_EQ(rc, 2);
    EXPECT_NE(out.find("plot: give --telemetry, --compare or --footprint"), std::string::npos);
    const std::string f = tmp("p.csv");
    writeFile(f, "t_s,program\n1,63\n");
    out = lmguide("plot --telemetry " + f + " --out " + tmp("figs"), rc);
    EXPECT_EQ(rc, 2);
    EXPECT_NE(out.find(f + ":1: missing column 'altitude_ft' (needed for the figures)"),
              std::string::npos)
        << out;
    const std::string s = tmp("bad_summary.json");
    writeFile(s, "{\"mission\": \"apollo12\"}");
    writeFile(f, csvOf(test::SyntheticRun{}.rows()));
    out = lmguide("plot --telemetry " + f + " --summary " + s + " --out " + tmp("figs"), rc);
    EXPECT_EQ(rc, 2);
    EXPECT_NE(out.find(s + ": key 'arith': missing"), std::string::npos) << out;
    out = lmguide("plot --compare /no/such/dir --out " + tmp("figs"), rc);
    EXPECT_EQ(rc, 2);
    EXPECT_NE(out.find("not a directory"), std::string::npos) << out;
    out = lmguide("plot --footprint " + f + " --out " + tmp("figs"), rc);
    EXPECT_EQ(rc, 2);
    EXPECT_NE(out.find("needs --h0-ft"), std::string::npos) << out;
}

TEST(FootprintCli, ReportsTheExtent) {
    const FootprintGrid g = FootprintGrid::aroundEllipse(8000, 0.5);
    const std::vector<SiteOutcome> out = runFootprint(
        g,
        [](const FootprintCase& c) {
            SiteOutcome o;
            o.landed = true;
            o.objectivesMet = c.crossrangeFt == 0 && c.downrangeFt >= 0 && c.downrangeFt <= 16000;
            return o;
        },
        1);
    const std::string f = tmp("footprint.csv");
    writeFile(f, footprintCsv(out));
    int rc = -1;
    std::string text = lmguide("footprint --outcomes " + f + " --h0-ft 8000", rc);
    EXPECT_EQ(rc, 0) << text;
    EXPECT_NE(text.find("forward              16000 ft   2.00 H0   3.000 H0"), std::string::npos)
        << text;
    text = lmguide("footprint --json --outcomes " + f + " --h0-ft 8000", rc);
    EXPECT_EQ(rc, 0);
    EXPECT_EQ(nlohmann::json::parse(text)["forward_h0"], 2.0);
    writeFile(f, "downrange_ft,crossrange_ft,landed,objectives_met,miss_ft,failed\n0,0,1,x,,\n");
    text = lmguide("footprint --outcomes " + f + " --h0-ft 8000", rc);
    EXPECT_EQ(rc, 2);
    EXPECT_NE(text.find(f + ":2:7: column 'objectives_met': 'x' is not 0 or 1"), std::string::npos)
        << text;
    text = lmguide("footprint --outcomes " + f, rc); // --h0-ft is required
    EXPECT_EQ(rc, 2);
}

// `--mission` flies the grid: here a coarse one (--step-h0 2: 0, 2 and 4 H0 forward by
// -2, 0 and +2 H0 crossrange), on two threads, one progress line per site; --out writes
// the outcomes that --outcomes reads back to the same report.
TEST(FootprintCli, FliesTheGridOfAMission) {
    const std::string dir = tmp("fp");
    int rc = -1;
    std::string err;
    const std::string flown = lmguideSplit(
        "footprint --mission klumpp1968 --step-h0 2 --threads 2 --out " + dir, rc, err);
    ASSERT_EQ(rc, 0) << flown << err;
    EXPECT_NE(err.find("footprint: klumpp1968 (approach start), H0 8000 ft, 9 sites"),
              std::string::npos)
        << err;
    EXPECT_NE(err.find("[1/9] site "), std::string::npos) << err;
    EXPECT_NE(err.find("[9/9] site "), std::string::npos) << err;
    EXPECT_NE(err.find("site +0 ft downrange +0 ft crossrange: landed, reached"), std::string::npos)
        << err;
    const std::string read =
        lmguideSplit("footprint --outcomes " + dir + "/footprint.csv --h0-ft 8000", rc, err);
    EXPECT_EQ(rc, 0) << err;
    EXPECT_EQ(read, flown);
    // --mission and --outcomes exclude each other; one of them is needed; a bad mission exits 2.
    std::string text = lmguide("footprint --mission klumpp1968 --outcomes " + dir + "/footprint.csv", rc);
    EXPECT_EQ(rc, 2) << text;
    text = lmguide("footprint --h0-ft 8000", rc);
    EXPECT_EQ(rc, 2) << text;
    EXPECT_NE(text.find("give --mission (fly the grid) or --outcomes (read one)"), std::string::npos)
        << text;
    text = lmguide("footprint --mission no_such_mission", rc);
    EXPECT_EQ(rc, 2) << text;
    std::filesystem::remove_all(dir);
}
