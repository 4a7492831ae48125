#include "core/sign.h"
#include "core/vec.h"

#include <gtest/gtest.h>

using namespace vo;

TEST(Sign, Arithmetic) {
    EXPECT_EQ(-Sign::positive, Sign::negative);
    EXPECT_EQ(-Sign::zero, Sign::zero);
    EXPECT_EQ(Sign::negative * Sign::negative, Sign::positive);
    EXPECT_EQ(Sign::negative * Sign::zero, Sign::zero);
    EXPECT_EQ(sign_of(-0.0), Sign::zero);
    EXPECT_EQ(sign_of(1e-320), Sign::positive);
}

TEST(Bounds3, ExtendAndEmpty) {
    Bounds3 b;
    EXPECT_TRUE(b.empty());
    b.extend({1, 2, 3});
    b.extend({-1, 0, 5});
    EXPECT_FALSE(b.empty());
    EXPECT_EQ(b.lo, (Vec3{-1, 0, 3}));
    EXPECT_EQ(b.hi, (Vec3{1, 2, 5}));
    EXPECT_EQ(b.center(), (Vec3{0, 1, 4}));
}
