// Draws nothing: lists the backends Pace made available by linking (gl registers itself).
// `unused` is a deliberate warning in the application's own code.
#include <cstdio>

#include <pace/pace.hpp>

int main() {
    int unused = 0;
    const std::string names = pace::backend_names();
    std::printf("app: backends %s\n", names.c_str());
    return names.find("gl") == std::string::npos ? 1 : 0;
}
