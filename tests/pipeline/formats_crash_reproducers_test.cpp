// Every input that once crashed a reader (support/crash_reproducers.h) now fails to load with
// a tvm::Error naming the file and what was expected: no std::bad_alloc, no abort, nothing
// else thrown.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "pipeline/formats/sequence_loader.h"
#include "pipeline/model/error.h"
#include "support/crash_reproducers.h"
#include "support/test_paths.h"

namespace tvm {
namespace {

using ::testing::HasSubstr;

TEST(FormatsCrashReproducers, EachFailsWithAnErrorNamingTheFile) {
  for (const test::CrashReproducer& reproducer : test::crashReproducers()) {
    SCOPED_TRACE(reproducer.name);
    test::ScratchDir scratch;
    const std::filesystem::path folder = scratch / "seq";
    test::writeReproducer(reproducer, folder);
    std::string message;
    try {
      loadSequence(folder);
      ADD_FAILURE() << "loaded without an error";
    } catch (const Error& e) {
      message = e.what();
    } catch (const std::exception& e) {
      ADD_FAILURE() << "threw " << typeid(e).name() << " (" << e.what()
                    << ") instead of tvm::Error";
    }
    EXPECT_THAT(message, HasSubstr(reproducer.badFile));
    EXPECT_THAT(message, HasSubstr(reproducer.expected));
  }
}

}  // namespace
}  // namespace tvm
