// What the workstation does with its autosave, as a process the kill harness can kill: opens
// a sequence in an edit document, commits the strokes of an edit log one by one and, after
// each, writes the autosave exactly as the workstation does after every history change
// (edit/document_files.h, writeAutosave; app/gui/edit_autosave.cpp calls the same).
//   tvm_test_autosave_writer INPUT_FOLDER EDIT_LOG AUTOSAVE_FILE
#include <exception>
#include <iostream>
#include <memory>

#include "pipeline/edit/document_files.h"
#include "pipeline/edit/edit_document.h"
#include "pipeline/edit/edit_log.h"
#include "pipeline/formats/sequence_loader.h"

int main(int argc, char** argv) {
  if (argc != 4) {
    std::cerr << "usage: tvm_test_autosave_writer INPUT_FOLDER EDIT_LOG AUTOSAVE_FILE\n";
    return 2;
  }
  try {
    const std::filesystem::path input = argv[1];
    const tvm::EditLog log = tvm::readEditLog(argv[2]);
    tvm::EditDocument document(
        std::make_unique<tvm::EditSession>(tvm::loadSequence(input), log.settings), input);
    for (const tvm::Stroke& stroke : log.strokes) {
      document.commit(stroke);
      tvm::writeAutosave(argv[3], input, document.editLog());
    }
    return 0;
  } catch (const std::exception& error) {
    std::cerr << "tvm_test_autosave_writer: " << error.what() << "\n";
    return 1;
  }
}
