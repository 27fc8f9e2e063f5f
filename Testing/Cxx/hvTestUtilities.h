// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
// Small helpers shared by the C++ tests: a check that counts failures and an
// observer that captures VTK errors so that error paths can be asserted.
#ifndef hvTestUtilities_h
#define hvTestUtilities_h

#include "vtkCommand.h"
#include "vtkObject.h"

#include <cstdio>
#include <string>

namespace hvtest
{
inline int& Failures()
{
  static int failures = 0;
  return failures;
}

inline void Check(bool ok, const std::string& what)
{
  std::printf("%s: %s\n", ok ? "OK  " : "FAIL", what.c_str());
  if (!ok)
  {
    ++Failures();
  }
}

/** Error/warning catcher: attach to an object, then ask whether a message arrived. */
class MessageCatcher : public vtkCommand
{
public:
  static MessageCatcher* New() { return new MessageCatcher; }
  void Execute(vtkObject*, unsigned long event, void* data) override
  {
    std::string& target = event == vtkCommand::ErrorEvent ? this->Error : this->Warning;
    target += data ? static_cast<const char*>(data) : "";
  }
  void Watch(vtkObject* object)
  {
    object->AddObserver(vtkCommand::ErrorEvent, this);
    object->AddObserver(vtkCommand::WarningEvent, this);
  }
  void Clear()
  {
    this->Error.clear();
    this->Warning.clear();
  }
  bool ErrorContains(const std::string& s) const
  {
    return this->Error.find(s) != std::string::npos;
  }
  std::string Error, Warning;
};
}

#endif
