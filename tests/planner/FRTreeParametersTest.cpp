// FRTree's OMPL parameters: every numeric parameter's declared range is exactly what its setter accepts (both ends
// are accepted, a value just outside either is refused and leaves the parameter unchanged), and every default lies
// inside its range.
#include <gtest/gtest.h>

#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include <ompl/base/GenericParam.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/util/Console.h>

#include "ompl_frtree/adapter/StatePose.h"
#include "ompl_frtree/planner/FRTree.h"

namespace ob = ompl::base;
using namespace ompl_frtree;

namespace
{
    std::shared_ptr<FRTree> makePlanner()
    {
        auto si = std::make_shared<ob::SpaceInformation>(
            makeSE2StateSpace(Box2(Eigen::Vector2d(0, 0), Eigen::Vector2d(5, 3))));
        return std::make_shared<FRTree>(si);
    }

    // "low:step:high" as three numbers.
    std::vector<double> rangeNumbers(const std::string &range)
    {
        std::vector<double> numbers;
        std::istringstream in(range);
        for (std::string item; std::getline(in, item, ':');)
            numbers.push_back(std::stod(item));
        return numbers;
    }

    std::string text(double value)
    {
        std::ostringstream out;
        out << std::setprecision(17) << value;
        return out.str();
    }

    // Whether setParam takes the value: refusals are a false return or an exception.
    bool accepts(FRTree &planner, const std::string &name, const std::string &value)
    {
        try
        {
            return planner.params().setParam(name, value);
        }
        catch (const std::exception &)
        {
            return false;
        }
    }
}  // namespace

TEST(FRTreeParameters, DeclaredRangesAreExactlyWhatTheSettersAccept)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);  // a refused value is also logged by ParamSet
    auto probe = makePlanner();
    int numeric = 0;
    for (const auto &[name, param] : probe->params().getParams())
    {
        const std::string range = param->getRangeSuggestion();
        if (range.find(',') != std::string::npos)
            continue;  // a choice (goal_selection): tested with its values in FRTreeTest
        ++numeric;
        const std::vector<double> r = rangeNumbers(range);
        ASSERT_EQ(r.size(), 3u) << name << " declares '" << range << "'";
        const double low = r[0], step = r[1], high = r[2];
        EXPECT_LT(low, high) << name;
        EXPECT_GT(step, 0.0) << name;
        const bool integer = dynamic_cast<ob::SpecificParam<unsigned int> *>(param.get()) != nullptr;

        const std::string defaultValue = param->getValue();
        const double value = std::stod(defaultValue);
        EXPECT_GE(value, low) << name << " default " << defaultValue;
        EXPECT_LE(value, high) << name << " default " << defaultValue;

        for (const double end : {low, high})
        {
            auto planner = makePlanner();
            EXPECT_TRUE(accepts(*planner, name, text(end))) << name << " = " << text(end);
            EXPECT_EQ(std::stod(planner->params().getParams().at(name)->getValue()), end) << name;
        }
        std::vector<double> outside{integer ? high + 1.0 : std::nextafter(high, 2.0 * high + 1.0)};
        if (!integer)
            outside.push_back(std::nextafter(low, -std::numeric_limits<double>::infinity()));
        else if (low >= 1.0)
            outside.push_back(low - 1.0);
        for (const double out : outside)
        {
            auto planner = makePlanner();
            EXPECT_FALSE(accepts(*planner, name, text(out))) << name << " = " << text(out);
            EXPECT_EQ(planner->params().getParams().at(name)->getValue(), defaultValue) << name << " changed";
        }
        auto planner = makePlanner();
        EXPECT_FALSE(accepts(*planner, name, "nan")) << name;
    }
    EXPECT_EQ(numeric, 26);
}

TEST(FRTreeParameters, SettersRefuseOutsideTheRangeWithTheRangeInTheMessage)
{
    auto planner = makePlanner();
    try
    {
        planner->setSensorRange(100.5);
        ADD_FAILURE() << "sensor_range 100.5 accepted";
    }
    catch (const ompl::Exception &e)
    {
        EXPECT_STREQ(e.what(), "FRTree: parameter sensor_range must be in [0.5, 100] (got 100.5)");
    }
    EXPECT_THROW(planner->setMaxReplans(0), ompl::Exception);
    EXPECT_THROW(planner->setDirectionBias(std::nan("")), ompl::Exception);
    EXPECT_THROW(planner->setKnots(61), ompl::Exception);
    EXPECT_EQ(planner->getMaxReplans(), 400u);
    EXPECT_EQ(planner->getKnots(), std::stoul(planner->params().getParams().at("knots")->getValue()));
}
