// vtk_messages.h -- how the VTK code's messages are made (not installed; C++
// only): VTK's own error and warning text captured, and names quoted. Used
// by the adapter (poly.cxx, poly_write.cxx, poly_read.cxx) and by the
// benchmark's VTK-alone peer (bench/vtk_peer.cxx).
//
// VTK reports most failures through vtkErrorMacro, which prints to the
// vtkOutputWindow unless the object has an ErrorEvent observer. We attach a
// small observer (ErrorCatcher) to every VTK object we drive so that the text
// ends up in our own message and not on the user's stderr.
#ifndef FK_VTK_MESSAGES_H
#define FK_VTK_MESSAGES_H

#include <vtkCommand.h>
#include <vtkObject.h>

#include <cstddef>
#include <string>

namespace fk_vtk_internal {

// s in single quotes, "(null)" for NULL: how messages name files and arrays.
inline std::string quoted(const char *s)
{
    return std::string("'") + (s ? s : "(null)") + "'";
}

// Collects the text of VTK ErrorEvent / WarningEvent on the objects it
// observes. VTK formats it as "ERROR: In <file>, line <n>\n<class> (<ptr>):
// <text>\n\n"; we keep only <text>, which is what a user can act on.
class ErrorCatcher : public vtkCommand {
public:
    static ErrorCatcher *New() { return new ErrorCatcher; }
    void Execute(vtkObject *, unsigned long event, void *calldata) override
    {
        std::string msg = calldata ? static_cast<const char *>(calldata) : "";
        std::size_t nl = msg.find('\n');
        if (msg.rfind("ERROR: In ", 0) == 0 || msg.rfind("Warning: In ", 0) == 0) {
            if (nl != std::string::npos)
                msg.erase(0, nl + 1);
            std::size_t colon = msg.find("): ");
            if (colon != std::string::npos && colon < 80)
                msg.erase(0, colon + 3);
        }
        while (!msg.empty() && (msg.back() == '\n' || msg.back() == ' '))
            msg.pop_back();
        if (event == vtkCommand::ErrorEvent) {
            if (!errors.empty())
                errors += "; ";
            errors += msg;
        } else {
            if (!warnings.empty())
                warnings += "; ";
            warnings += msg;
        }
    }
    void watch(vtkObject *o)
    {
        if (o) {
            o->AddObserver(vtkCommand::ErrorEvent, this);
            o->AddObserver(vtkCommand::WarningEvent, this);
        }
    }
    std::string errors, warnings;
};

} // namespace fk_vtk_internal

#endif
