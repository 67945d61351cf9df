// The one source of the targets that build the tests' precompiled headers (cmake/TestPch.cmake);
// never run.
int main() {
  return 0;
}
