# GENERATED FILE, DO NOT EDIT: written by nhm-sym 0.1.0 (`make generate`) from
# templates/cmake/Makefile.jinja (sympy 1.14.0, casadi 3.8.2, jinja2 3.1.6).
#
# The generated C as libnhm_sym.a and libnhm_sym.so with a plain (POSIX) make, for builds
# without CMake:
#   make -C generated/c                       # both libraries, here
#   make -C generated/c install PREFIX=/opt/nhm   # lib/ and include/nhm_sym/ under PREFIX
# CFLAGS keeps the warning set; add -DNHM_REAL_FLOAT to it for real = float.
CC = cc
CFLAGS = -std=c99 -O2 -Wall -Wextra -Wpedantic -Werror
ARFLAGS = rcs
PREFIX = /usr/local
DESTDIR =
OBJDIR = obj

SOURCES = nhm_plant.c nhm_plant_lugre.c nhm_reduced_plant.c nhm_reduced_plant_lugre.c nhm_plant_valve.c nhm_plant_lugre_valve.c nhm_reduced_plant_valve.c nhm_reduced_plant_lugre_valve.c nhm_paper_ctrl.c nhm_paper_reduced_ctrl.c nhm_paper_virtual.c nhm_paper_reduced_virtual.c nhm_reduced_ctrl.c nhm_ctrl.c nhm_reduced_virtual.c nhm_virtual.c nhm_rig_reduced_ctrl.c nhm_rig_ctrl.c nhm_reduced_observer.c nhm_observer.c nhm_paper_controller.c nhm_paper_reduced_controller.c nhm_ours_reduced_controller.c nhm_ours_controller.c nhm_ours_rig_reduced_controller.c nhm_ours_rig_controller.c
HEADERS = nhm_common.h nhm_plant.h nhm_plant_lugre.h nhm_reduced_plant.h nhm_reduced_plant_lugre.h nhm_plant_valve.h nhm_plant_lugre_valve.h nhm_reduced_plant_valve.h nhm_reduced_plant_lugre_valve.h nhm_paper_ctrl.h nhm_paper_reduced_ctrl.h nhm_paper_virtual.h nhm_paper_reduced_virtual.h nhm_reduced_ctrl.h nhm_ctrl.h nhm_reduced_virtual.h nhm_virtual.h nhm_rig_reduced_ctrl.h nhm_rig_ctrl.h nhm_reduced_observer.h nhm_observer.h nhm_paper_controller.h nhm_paper_reduced_controller.h nhm_ours_reduced_controller.h nhm_ours_controller.h nhm_ours_rig_reduced_controller.h nhm_ours_rig_controller.h
STATIC_OBJS = $(OBJDIR)/static/nhm_plant.o $(OBJDIR)/static/nhm_plant_lugre.o $(OBJDIR)/static/nhm_reduced_plant.o $(OBJDIR)/static/nhm_reduced_plant_lugre.o $(OBJDIR)/static/nhm_plant_valve.o $(OBJDIR)/static/nhm_plant_lugre_valve.o $(OBJDIR)/static/nhm_reduced_plant_valve.o $(OBJDIR)/static/nhm_reduced_plant_lugre_valve.o $(OBJDIR)/static/nhm_paper_ctrl.o $(OBJDIR)/static/nhm_paper_reduced_ctrl.o $(OBJDIR)/static/nhm_paper_virtual.o $(OBJDIR)/static/nhm_paper_reduced_virtual.o $(OBJDIR)/static/nhm_reduced_ctrl.o $(OBJDIR)/static/nhm_ctrl.o $(OBJDIR)/static/nhm_reduced_virtual.o $(OBJDIR)/static/nhm_virtual.o $(OBJDIR)/static/nhm_rig_reduced_ctrl.o $(OBJDIR)/static/nhm_rig_ctrl.o $(OBJDIR)/static/nhm_reduced_observer.o $(OBJDIR)/static/nhm_observer.o $(OBJDIR)/static/nhm_paper_controller.o $(OBJDIR)/static/nhm_paper_reduced_controller.o $(OBJDIR)/static/nhm_ours_reduced_controller.o $(OBJDIR)/static/nhm_ours_controller.o $(OBJDIR)/static/nhm_ours_rig_reduced_controller.o $(OBJDIR)/static/nhm_ours_rig_controller.o
SHARED_OBJS = $(OBJDIR)/shared/nhm_plant.o $(OBJDIR)/shared/nhm_plant_lugre.o $(OBJDIR)/shared/nhm_reduced_plant.o $(OBJDIR)/shared/nhm_reduced_plant_lugre.o $(OBJDIR)/shared/nhm_plant_valve.o $(OBJDIR)/shared/nhm_plant_lugre_valve.o $(OBJDIR)/shared/nhm_reduced_plant_valve.o $(OBJDIR)/shared/nhm_reduced_plant_lugre_valve.o $(OBJDIR)/shared/nhm_paper_ctrl.o $(OBJDIR)/shared/nhm_paper_reduced_ctrl.o $(OBJDIR)/shared/nhm_paper_virtual.o $(OBJDIR)/shared/nhm_paper_reduced_virtual.o $(OBJDIR)/shared/nhm_reduced_ctrl.o $(OBJDIR)/shared/nhm_ctrl.o $(OBJDIR)/shared/nhm_reduced_virtual.o $(OBJDIR)/shared/nhm_virtual.o $(OBJDIR)/shared/nhm_rig_reduced_ctrl.o $(OBJDIR)/shared/nhm_rig_ctrl.o $(OBJDIR)/shared/nhm_reduced_observer.o $(OBJDIR)/shared/nhm_observer.o $(OBJDIR)/shared/nhm_paper_controller.o $(OBJDIR)/shared/nhm_paper_reduced_controller.o $(OBJDIR)/shared/nhm_ours_reduced_controller.o $(OBJDIR)/shared/nhm_ours_controller.o $(OBJDIR)/shared/nhm_ours_rig_reduced_controller.o $(OBJDIR)/shared/nhm_ours_rig_controller.o

all: libnhm_sym.a libnhm_sym.so

libnhm_sym.a: $(STATIC_OBJS)
	$(AR) $(ARFLAGS) $@ $(STATIC_OBJS)

libnhm_sym.so: $(SHARED_OBJS)
	$(CC) $(CFLAGS) -shared -o $@ $(SHARED_OBJS) -lm

$(OBJDIR)/static/nhm_plant.o: nhm_plant.c $(HEADERS)
	mkdir -p $(OBJDIR)/static
	$(CC) $(CFLAGS) -c nhm_plant.c -o $@

$(OBJDIR)/shared/nhm_plant.o: nhm_plant.c $(HEADERS)
	mkdir -p $(OBJDIR)/shared
	$(CC) $(CFLAGS) -fPIC -c nhm_plant.c -o $@

$(OBJDIR)/static/nhm_plant_lugre.o: nhm_plant_lugre.c $(HEADERS)
	mkdir -p $(OBJDIR)/static
	$(CC) $(CFLAGS) -c nhm_plant_lugre.c -o $@

$(OBJDIR)/shared/nhm_plant_lugre.o: nhm_plant_lugre.c $(HEADERS)
	mkdir -p $(OBJDIR)/shared
	$(CC) $(CFLAGS) -fPIC -c nhm_plant_lugre.c -o $@

$(OBJDIR)/static/nhm_reduced_plant.o: nhm_reduced_plant.c $(HEADERS)
	mkdir -p $(OBJDIR)/static
	$(CC) $(CFLAGS) -c nhm_reduced_plant.c -o $@

$(OBJDIR)/shared/nhm_reduced_plant.o: nhm_reduced_plant.c $(HEADERS)
	mkdir -p $(OBJDIR)/shared
	$(CC) $(CFLAGS) -fPIC -c nhm_reduced_plant.c -o $@

$(OBJDIR)/static/nhm_reduced_plant_lugre.o: nhm_reduced_plant_lugre.c $(HEADERS)
	mkdir -p $(OBJDIR)/static
	$(CC) $(CFLAGS) -c nhm_reduced_plant_lugre.c -o $@

$(OBJDIR)/shared/nhm_reduced_plant_lugre.o: nhm_reduced_plant_lugre.c $(HEADERS)
	mkdir -p $(OBJDIR)/shared
	$(CC) $(CFLAGS) -fPIC -c nhm_reduced_plant_lugre.c -o $@

$(OBJDIR)/static/nhm_plant_valve.o: nhm_plant_valve.c $(HEADERS)
	mkdir -p $(OBJDIR)/static
	$(CC) $(CFLAGS) -c nhm_plant_valve.c -o $@

$(OBJDIR)/shared/nhm_plant_valve.o: nhm_plant_valve.c $(HEADERS)
	mkdir -p $(OBJDIR)/shared
	$(CC) $(CFLAGS) -fPIC -c nhm_plant_valve.c -o $@

$(OBJDIR)/static/nhm_plant_lugre_valve.o: nhm_plant_lugre_valve.c $(HEADERS)
	mkdir -p $(OBJDIR)/static
	$(CC) $(CFLAGS) -c nhm_plant_lugre_valve.c -o $@

$(OBJDIR)/shared/nhm_plant_lugre_valve.o: nhm_plant_lugre_valve.c $(HEADERS)
	mkdir -p $(OBJDIR)/shared
	$(CC) $(CFLAGS) -fPIC -c nhm_plant_lugre_valve.c -o $@

$(OBJDIR)/static/nhm_reduced_plant_valve.o: nhm_reduced_plant_valve.c $(HEADERS)
	mkdir -p $(OBJDIR)/static
	$(CC) $(CFLAGS) -c nhm_reduced_plant_valve.c -o $@

$(OBJDIR)/shared/nhm_reduced_plant_valve.o: nhm_reduced_plant_valve.c $(HEADERS)
	mkdir -p $(OBJDIR)/shared
	$(CC) $(CFLAGS) -fPIC -c nhm_reduced_plant_valve.c -o $@

$(OBJDIR)/static/nhm_reduced_plant_lugre_valve.o: nhm_reduced_plant_lugre_valve.c $(HEADERS)
	mkdir -p $(OBJDIR)/static
	$(CC) $(CFLAGS) -c nhm_reduced_plant_lugre_valve.c -o $@

$(OBJDIR)/shared/nhm_reduced_plant_lugre_valve.o: nhm_reduced_plant_lugre_valve.c $(HEADERS)
	mkdir -p $(OBJDIR)/shared
	$(CC) $(CFLAGS) -fPIC -c nhm_reduced_plant_lugre_valve.c -o $@

$(OBJDIR)/static/nhm_paper_ctrl.o: nhm_paper_ctrl.c $(HEADERS)
	mkdir -p $(OBJDIR)/static
	$(CC) $(CFLAGS) -c nhm_paper_ctrl.c -o $@

$(OBJDIR)/shared/nhm_paper_ctrl.o: nhm_paper_ctrl.c $(HEADERS)
	mkdir -p $(OBJDIR)/shared
	$(CC) $(CFLAGS) -fPIC -c nhm_paper_ctrl.c -o $@

$(OBJDIR)/static/nhm_paper_reduced_ctrl.o: nhm_paper_reduced_ctrl.c $(HEADERS)
	mkdir -p $(OBJDIR)/static
	$(CC) $(CFLAGS) -c nhm_paper_reduced_ctrl.c -o $@

$(OBJDIR)/shared/nhm_paper_reduced_ctrl.o: nhm_paper_reduced_ctrl.c $(HEADERS)
	mkdir -p $(OBJDIR)/shared
	$(CC) $(CFLAGS) -fPIC -c nhm_paper_reduced_ctrl.c -o $@

$(OBJDIR)/static/nhm_paper_virtual.o: nhm_paper_virtual.c $(HEADERS)
	mkdir -p $(OBJDIR)/static
	$(CC) $(CFLAGS) -c nhm_paper_virtual.c -o $@

$(OBJDIR)/shared/nhm_paper_virtual.o: nhm_paper_virtual.c $(HEADERS)
	mkdir -p $(OBJDIR)/shared
	$(CC) $(CFLAGS) -fPIC -c nhm_paper_virtual.c -o $@

$(OBJDIR)/static/nhm_paper_reduced_virtual.o: nhm_paper_reduced_virtual.c $(HEADERS)
	mkdir -p $(OBJDIR)/static
	$(CC) $(CFLAGS) -c nhm_paper_reduced_virtual.c -o $@

$(OBJDIR)/shared/nhm_paper_reduced_virtual.o: nhm_paper_reduced_virtual.c $(HEADERS)
	mkdir -p $(OBJDIR)/shared
	$(CC) $(CFLAGS) -fPIC -c nhm_paper_reduced_virtual.c -o $@

$(OBJDIR)/static/nhm_reduced_ctrl.o: nhm_reduced_ctrl.c $(HEADERS)
	mkdir -p $(OBJDIR)/static
	$(CC) $(CFLAGS) -c nhm_reduced_ctrl.c -o $@

$(OBJDIR)/shared/nhm_reduced_ctrl.o: nhm_reduced_ctrl.c $(HEADERS)
	mkdir -p $(OBJDIR)/shared
	$(CC) $(CFLAGS) -fPIC -c nhm_reduced_ctrl.c -o $@

$(OBJDIR)/static/nhm_ctrl.o: nhm_ctrl.c $(HEADERS)
	mkdir -p $(OBJDIR)/static
	$(CC) $(CFLAGS) -c nhm_ctrl.c -o $@

$(OBJDIR)/shared/nhm_ctrl.o: nhm_ctrl.c $(HEADERS)
	mkdir -p $(OBJDIR)/shared
	$(CC) $(CFLAGS) -fPIC -c nhm_ctrl.c -o $@

$(OBJDIR)/static/nhm_reduced_virtual.o: nhm_reduced_virtual.c $(HEADERS)
	mkdir -p $(OBJDIR)/static
	$(CC) $(CFLAGS) -c nhm_reduced_virtual.c -o $@

$(OBJDIR)/shared/nhm_reduced_virtual.o: nhm_reduced_virtual.c $(HEADERS)
	mkdir -p $(OBJDIR)/shared
	$(CC) $(CFLAGS) -fPIC -c nhm_reduced_virtual.c -o $@

$(OBJDIR)/static/nhm_virtual.o: nhm_virtual.c $(HEADERS)
	mkdir -p $(OBJDIR)/static
	$(CC) $(CFLAGS) -c nhm_virtual.c -o $@

$(OBJDIR)/shared/nhm_virtual.o: nhm_virtual.c $(HEADERS)
	mkdir -p $(OBJDIR)/shared
	$(CC) $(CFLAGS) -fPIC -c nhm_virtual.c -o $@

$(OBJDIR)/static/nhm_rig_reduced_ctrl.o: nhm_rig_reduced_ctrl.c $(HEADERS)
	mkdir -p $(OBJDIR)/static
	$(CC) $(CFLAGS) -c nhm_rig_reduced_ctrl.c -o $@

$(OBJDIR)/shared/nhm_rig_reduced_ctrl.o: nhm_rig_reduced_ctrl.c $(HEADERS)
	mkdir -p $(OBJDIR)/shared
	$(CC) $(CFLAGS) -fPIC -c nhm_rig_reduced_ctrl.c -o $@

$(OBJDIR)/static/nhm_rig_ctrl.o: nhm_rig_ctrl.c $(HEADERS)
	mkdir -p $(OBJDIR)/static
	$(CC) $(CFLAGS) -c nhm_rig_ctrl.c -o $@

$(OBJDIR)/shared/nhm_rig_ctrl.o: nhm_rig_ctrl.c $(HEADERS)
	mkdir -p $(OBJDIR)/shared
	$(CC) $(CFLAGS) -fPIC -c nhm_rig_ctrl.c -o $@

$(OBJDIR)/static/nhm_reduced_observer.o: nhm_reduced_observer.c $(HEADERS)
	mkdir -p $(OBJDIR)/static
	$(CC) $(CFLAGS) -c nhm_reduced_observer.c -o $@

$(OBJDIR)/shared/nhm_reduced_observer.o: nhm_reduced_observer.c $(HEADERS)
	mkdir -p $(OBJDIR)/shared
	$(CC) $(CFLAGS) -fPIC -c nhm_reduced_observer.c -o $@

$(OBJDIR)/static/nhm_observer.o: nhm_observer.c $(HEADERS)
	mkdir -p $(OBJDIR)/static
	$(CC) $(CFLAGS) -c nhm_observer.c -o $@

$(OBJDIR)/shared/nhm_observer.o: nhm_observer.c $(HEADERS)
	mkdir -p $(OBJDIR)/shared
	$(CC) $(CFLAGS) -fPIC -c nhm_observer.c -o $@

$(OBJDIR)/static/nhm_paper_controller.o: nhm_paper_controller.c $(HEADERS)
	mkdir -p $(OBJDIR)/static
	$(CC) $(CFLAGS) -c nhm_paper_controller.c -o $@

$(OBJDIR)/shared/nhm_paper_controller.o: nhm_paper_controller.c $(HEADERS)
	mkdir -p $(OBJDIR)/shared
	$(CC) $(CFLAGS) -fPIC -c nhm_paper_controller.c -o $@

$(OBJDIR)/static/nhm_paper_reduced_controller.o: nhm_paper_reduced_controller.c $(HEADERS)
	mkdir -p $(OBJDIR)/static
	$(CC) $(CFLAGS) -c nhm_paper_reduced_controller.c -o $@

$(OBJDIR)/shared/nhm_paper_reduced_controller.o: nhm_paper_reduced_controller.c $(HEADERS)
	mkdir -p $(OBJDIR)/shared
	$(CC) $(CFLAGS) -fPIC -c nhm_paper_reduced_controller.c -o $@

$(OBJDIR)/static/nhm_ours_reduced_controller.o: nhm_ours_reduced_controller.c $(HEADERS)
	mkdir -p $(OBJDIR)/static
	$(CC) $(CFLAGS) -c nhm_ours_reduced_controller.c -o $@

$(OBJDIR)/shared/nhm_ours_reduced_controller.o: nhm_ours_reduced_controller.c $(HEADERS)
	mkdir -p $(OBJDIR)/shared
	$(CC) $(CFLAGS) -fPIC -c nhm_ours_reduced_controller.c -o $@

$(OBJDIR)/static/nhm_ours_controller.o: nhm_ours_controller.c $(HEADERS)
	mkdir -p $(OBJDIR)/static
	$(CC) $(CFLAGS) -c nhm_ours_controller.c -o $@

$(OBJDIR)/shared/nhm_ours_controller.o: nhm_ours_controller.c $(HEADERS)
	mkdir -p $(OBJDIR)/shared
	$(CC) $(CFLAGS) -fPIC -c nhm_ours_controller.c -o $@

$(OBJDIR)/static/nhm_ours_rig_reduced_controller.o: nhm_ours_rig_reduced_controller.c $(HEADERS)
	mkdir -p $(OBJDIR)/static
	$(CC) $(CFLAGS) -c nhm_ours_rig_reduced_controller.c -o $@

$(OBJDIR)/shared/nhm_ours_rig_reduced_controller.o: nhm_ours_rig_reduced_controller.c $(HEADERS)
	mkdir -p $(OBJDIR)/shared
	$(CC) $(CFLAGS) -fPIC -c nhm_ours_rig_reduced_controller.c -o $@

$(OBJDIR)/static/nhm_ours_rig_controller.o: nhm_ours_rig_controller.c $(HEADERS)
	mkdir -p $(OBJDIR)/static
	$(CC) $(CFLAGS) -c nhm_ours_rig_controller.c -o $@

$(OBJDIR)/shared/nhm_ours_rig_controller.o: nhm_ours_rig_controller.c $(HEADERS)
	mkdir -p $(OBJDIR)/shared
	$(CC) $(CFLAGS) -fPIC -c nhm_ours_rig_controller.c -o $@

install: libnhm_sym.a libnhm_sym.so
	mkdir -p $(DESTDIR)$(PREFIX)/lib $(DESTDIR)$(PREFIX)/include/nhm_sym
	cp libnhm_sym.a libnhm_sym.so $(DESTDIR)$(PREFIX)/lib/
	cp $(HEADERS) $(DESTDIR)$(PREFIX)/include/nhm_sym/

clean:
	rm -rf $(OBJDIR) libnhm_sym.a libnhm_sym.so

.PHONY: all install clean
