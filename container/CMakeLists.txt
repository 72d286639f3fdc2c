# container/: see container.h
