# Command line, banner, log and runMain of libraries/core.
gcsph_add_test(gcsphCoreCommandLineTest SOURCES CommandLineTest.cpp DEPENDS gcsph::core)
gcsph_add_test(gcsphCoreBannerTest SOURCES BannerTest.cpp DEPENDS gcsph::core)
gcsph_add_test(gcsphCoreLogTest SOURCES LogTest.cpp DEPENDS gcsph::core)
