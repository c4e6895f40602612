# tv_widgets (Qt5 + VTK views) arrives with the workstation issue.
