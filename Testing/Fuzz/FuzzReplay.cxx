// SPDX-License-Identifier: BSD-3-Clause
// A main() for the fuzz targets where libFuzzer is not used (gcc builds, ctest): runs
// the target once on every file named, or in every folder named.
#include <cstdint>
#include <cstdio>
#include <dirent.h>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>
#include <sys/stat.h>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

namespace
{
int RunFile(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
  {
    std::cerr << "cannot read " << path << std::endl;
    return 1;
  }
  const std::vector<char> bytes(
    (std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  LLVMFuzzerTestOneInput(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size());
  return 0;
}
}

int main(int argc, char* argv[])
{
  int failures = 0, runs = 0;
  for (int i = 1; i < argc; ++i)
  {
    struct stat st;
    if (stat(argv[i], &st) == 0 && S_ISDIR(st.st_mode))
    {
      DIR* dir = opendir(argv[i]);
      while (dirent* e = dir ? readdir(dir) : nullptr)
      {
        const std::string name = e->d_name;
        if (name != "." && name != ".." && name[0] != '.')
        {
          failures += RunFile(std::string(argv[i]) + "/" + name);
          ++runs;
        }
      }
      if (dir)
      {
        closedir(dir);
      }
    }
    else
    {
      failures += RunFile(argv[i]);
      ++runs;
    }
  }
  std::cout << runs << " input(s) run" << std::endl;
  return failures ? 1 : 0;
}
