// The default surface source, the message collector and the error codes.
#include "FilterTestSupport.h"

#include "vtkPQArrayNames.h"

#include "vtkPQDefaultSurfaceSource.h"
#include "vtkPQErrorCode.h"

#include <vtkDataArray.h>
#include <vtkErrorCode.h>
#include <vtkFieldData.h>

#include <gtest/gtest.h>

#include <sstream>

namespace pqmesh
{
namespace
{

TEST(DefaultSurfaceSource, MatchesTheCoreGeneratorAndValidates)
{
  vtkNew<vtkPQDefaultSurfaceSource> source;
  EXPECT_EQ(source->GetEdgeLength(), 0.2);
  vtkNew<vtkPQMeshValidator> validator;
  validator->SetInputConnection(source->GetOutputPort());
  validator->Update();
  vtkPolyData* surface = validator->GetOutput();
  EXPECT_EQ(validator->GetNumberOfIssues(), 0);
  EXPECT_GE(surface->GetNumberOfPolys(), 20000);
  EXPECT_LE(surface->GetNumberOfPolys(), 50000);
  EXPECT_EQ(surface->GetFieldData()->GetArray(names::NumberOfBoundaryLoops)->GetTuple1(0), 1);
  source->SetEdgeLength(0.001);
  EXPECT_EQ(source->GetEdgeLength(), 0.02) << "clamped";
  std::ostringstream print;
  source->Print(print);
  EXPECT_NE(print.str().find("EdgeLength: 0.02"), std::string::npos);
}

TEST(MessageCollector, StripsVTKDecoration)
{
  EXPECT_EQ(vtkPQMessageCollector::StripDecoration(
              "ERROR: In /x/vtkThing.cxx, line 12\nvtkThing (0x55d0): it broke\n\n"),
    "it broke");
  EXPECT_EQ(
    vtkPQMessageCollector::StripDecoration("Warning: In a.cxx, line 1\nvtkA (0x1): careful"),
    "careful");
  EXPECT_EQ(vtkPQMessageCollector::StripDecoration("plain text"), "plain text");
  EXPECT_EQ(vtkPQMessageCollector::StripDecoration(nullptr), "");

  // A failing reader: one error, no executive noise, nothing on the output window.
  vtkNew<vtkPQMeshReader> reader;
  vtkNew<vtkPQMessageCollector> messages;
  messages->Watch(reader);
  reader->SetFileName("/no/such/file.vtp");
  reader->Update();
  ASSERT_EQ(messages->GetNumberOfErrors(), 1) << messages->GetErrorText();
  EXPECT_EQ(messages->GetError(0), "/no/such/file.vtp: no such file");
  messages->Clear();
  EXPECT_EQ(messages->GetNumberOfErrors(), 0);
}

TEST(ErrorCode, NamesAndKinds)
{
  EXPECT_STREQ(
    vtkPQErrorCode::GetStringFromErrorCode(vtkPQErrorCode::BadInputError), "BadInputError");
  EXPECT_STREQ(
    vtkPQErrorCode::GetStringFromErrorCode(vtkPQErrorCode::NumericalError), "NumericalError");
  EXPECT_STREQ(vtkPQErrorCode::GetStringFromErrorCode(vtkErrorCode::FileNotFoundError),
    vtkErrorCode::GetStringFromErrorCode(vtkErrorCode::FileNotFoundError));
  EXPECT_TRUE(vtkPQErrorCode::IsBadInput(vtkPQErrorCode::BadInputError));
  EXPECT_TRUE(vtkPQErrorCode::IsBadInput(vtkErrorCode::FileFormatError));
  EXPECT_FALSE(vtkPQErrorCode::IsBadInput(vtkPQErrorCode::NumericalError));
  EXPECT_FALSE(vtkPQErrorCode::IsBadInput(vtkErrorCode::NoError));
}

} // namespace
} // namespace pqmesh
