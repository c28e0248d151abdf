# Cross builds of every generated stateful controller (and the law it calls) for the
# Cortex-M, and the processor-in-the-loop images that run them in QEMU.
#
#   make -C embedded            every image: m4f (float) and m7 (double), and the host
#                               harnesses of both real types the emulator runs are compared with
#   make -C embedded BUILD=dir  the same under dir (default ../build/embedded)
#
# Targets: m4f = Cortex-M4F, single-precision FPU, real = float (-Wdouble-promotion: no
# double arithmetic on it); m7 = Cortex-M7 with the double-precision FPU, real = double.
# Each object also leaves its .su (stack of each function) and .ci (the call graph with
# those sizes) beside it, and each image its linker map, for embedded/measure.py.

GEN ?= ../generated/c
BUILD ?= ../build/embedded
CROSS ?= arm-none-eabi-
HOSTCC ?= cc

WARN = -std=c99 -O2 -Wall -Wextra -Wpedantic -Werror
ARCH_m4f = -mthumb -mcpu=cortex-m4 -mfpu=fpv4-sp-d16 -mfloat-abi=hard
ARCH_m7 = -mthumb -mcpu=cortex-m7 -mfpu=fpv5-d16 -mfloat-abi=hard
REAL_m4f = -DNHM_REAL_FLOAT -Wdouble-promotion
REAL_m7 =
REAL_float = -DNHM_REAL_FLOAT -Wdouble-promotion
REAL_double =
TARGETS = m4f m7
HOSTS = float double

CONTROLLERS := $(sort $(patsubst $(GEN)/%.c,%,$(wildcard $(GEN)/nhm_*_controller.c)))
# the law a controller calls: the generated header it includes
law_of = $(shell sed -n 's/^\#include "\(nhm_[a-z0-9_]*\)\.h"$$/\1/p' $(GEN)/$(1).h)
upper = $(shell echo $(1) | tr a-z A-Z)
pil_defs = -DPIL_PREFIX=$(1) -DPIL_UPPER=$(call upper,$(1)) -DPIL_HEADER='"$(1).h"'

HARNESS = harness.c pil.h
TARGET_RUNTIME = startup semihost pil_target

.PHONY: all clean
all: $(foreach t,$(TARGETS),$(foreach c,$(CONTROLLERS),$(BUILD)/$(t)/$(c).elf)) \
     $(foreach h,$(HOSTS),$(foreach c,$(CONTROLLERS),$(BUILD)/host-$(h)/$(c)))

# $(1): target. Generated sources, the runtime and the harness, per target.
define target_rules
$(BUILD)/$(1)/obj/%.o: $(GEN)/%.c $(wildcard $(GEN)/*.h) Makefile | $(BUILD)/$(1)/obj
	$(CROSS)gcc $(WARN) $(ARCH_$(1)) $(REAL_$(1)) -ffunction-sections -fdata-sections \
	    -fstack-usage -fcallgraph-info=su -I$(GEN) -c $$< -o $$@

$(BUILD)/$(1)/obj/rt_%.o: %.c pil.h semihost.h Makefile | $(BUILD)/$(1)/obj
	$(CROSS)gcc $(WARN) $(ARCH_$(1)) $(REAL_$(1)) -ffunction-sections -fdata-sections \
	    -fstack-usage -c $$< -o $$@

$(BUILD)/$(1)/obj:
	mkdir -p $$@
endef

# $(1): target, $(2): controller.
define image_rules
$(BUILD)/$(1)/obj/harness_$(2).o: $(HARNESS) $(wildcard $(GEN)/*.h) Makefile | $(BUILD)/$(1)/obj
	$(CROSS)gcc $(WARN) $(ARCH_$(1)) $(REAL_$(1)) -ffunction-sections -fdata-sections \
	    -fstack-usage -I$(GEN) $(call pil_defs,$(2)) -c harness.c -o $$@

$(BUILD)/$(1)/$(2).elf: $(BUILD)/$(1)/obj/harness_$(2).o $(BUILD)/$(1)/obj/$(2).o \
        $(BUILD)/$(1)/obj/$(call law_of,$(2)).o \
        $(foreach r,$(TARGET_RUNTIME),$(BUILD)/$(1)/obj/rt_$(r).o) cortex-m.ld Makefile
	$(CROSS)gcc $(ARCH_$(1)) -nostartfiles -specs=nano.specs -specs=nosys.specs \
	    -T cortex-m.ld -Wl,--gc-sections -Wl,-Map=$(BUILD)/$(1)/$(2).map \
	    $$(filter %.o,$$^) -lm -o $$@
endef

# $(1): real type, $(2): controller. The host build the emulator's results are compared to.
define host_rules
$(BUILD)/host-$(1)/$(2): $(HARNESS) pil_host.c $(GEN)/$(2).c $(GEN)/$(call law_of,$(2)).c \
        $(wildcard $(GEN)/*.h) Makefile
	mkdir -p $(BUILD)/host-$(1)
	$(HOSTCC) $(WARN) $(REAL_$(1)) -I$(GEN) $(call pil_defs,$(2)) harness.c pil_host.c \
	    $(GEN)/$(2).c $(GEN)/$(call law_of,$(2)).c -lm -o $$@
endef

$(foreach t,$(TARGETS),$(eval $(call target_rules,$(t))))
$(foreach t,$(TARGETS),$(foreach c,$(CONTROLLERS),$(eval $(call image_rules,$(t),$(c)))))
$(foreach h,$(HOSTS),$(foreach c,$(CONTROLLERS),$(eval $(call host_rules,$(h),$(c)))))

clean:
	rm -rf $(BUILD)
