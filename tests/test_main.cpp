// tests/test_main.cpp — the doctest runner for every brdfgen unit and integration test.
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>
