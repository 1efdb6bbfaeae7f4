// A program that needs a shared library (naoloop_deploy_fixture_lib): copied without it, ldd reports
// the library as not found, as on a robot that lacks one.
int naoloop_deploy_fixture();

int main() { return naoloop_deploy_fixture(); }
