"""Glue from a `clothbt.config.RobotConfig` (robot YAML) to a `MobileManipulatorDescription`.

Duck typed on the attributes it reads, so the control layer does not import the configuration
layer. The sim poses the arm root at `mount_pose` in the *mount link* frame, and the mount link
may sit below the base's root link through fixed joints (Husky: base_footprint -> base_link);
that fixed offset is read from the base URDF here.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any
from xml.etree import ElementTree

import numpy as np
import pinocchio as pin

from .._errors import RobotDescriptionError
from .description import MobileManipulatorDescription

TCP_FRAME_NAME = "clothbt_tcp"


def _origin(joint: ElementTree.Element, base_urdf: str) -> pin.SE3:
    origin = joint.find("origin")
    if origin is None:
        return pin.SE3.Identity()
    try:
        xyz = [float(v) for v in origin.get("xyz", "0 0 0").split()]
        rpy = [float(v) for v in origin.get("rpy", "0 0 0").split()]
    except ValueError as exc:
        raise RobotDescriptionError(
            f"joint '{joint.get('name')}' in {base_urdf} has a non-numeric origin: {exc}"
        ) from exc
    return pin.SE3(pin.rpy.rpyToMatrix(*rpy), np.array(xyz))


def _mount_link_in_root(base_urdf: str, root_link: str, mount_link: str) -> pin.SE3:
    """Fixed transform root_link -> mount_link of the base URDF.

    Walks the joints from the mount link up to the root by hand: pybullet_data's husky.urdf
    carries xacro leftovers elsewhere that Pinocchio's parser rejects.
    """
    if mount_link == root_link:
        return pin.SE3.Identity()
    try:
        tree = ElementTree.parse(base_urdf)
    except (OSError, ElementTree.ParseError) as exc:
        raise RobotDescriptionError(f"base URDF {base_urdf} could not be read: {exc}") from exc
    parent_joint = {
        child.get("link"): joint
        for joint in tree.getroot().iter("joint")
        if (child := joint.find("child")) is not None
    }
    transform = pin.SE3.Identity()
    link = mount_link
    while link != root_link:
        joint = parent_joint.get(link)
        if joint is None:
            raise RobotDescriptionError(
                f"arm.mount_link '{mount_link}' is not below base.root_link '{root_link}' in "
                f"{base_urdf}"
            )
        if joint.get("type") != "fixed":
            raise RobotDescriptionError(
                f"arm.mount_link '{mount_link}' is attached to base.root_link '{root_link}' "
                f"through the moving joint '{joint.get('name')}' in {base_urdf}: mount the arm "
                "on a link connected by fixed joints"
            )
        transform = _origin(joint, base_urdf) * transform
        parent = joint.find("parent")
        parent_link = None if parent is None else parent.get("link")
        if parent_link is None:
            raise RobotDescriptionError(
                f"joint '{joint.get('name')}' in {base_urdf} names no parent link"
            )
        link = parent_link
    return transform


def _vec3(values: Any) -> tuple[float, float, float]:
    x, y, z = (float(v) for v in values)
    return (x, y, z)


def description_from_robot_config(robot: Any) -> MobileManipulatorDescription:
    """Description of a loaded robot file (`clothbt.config.load_robot(...)`).

    Frames: base frame = base.root_link at base.standing_height; arm root = arm.mount_pose in
    arm.mount_link; tcp = arm.tcp_frame link composed with arm.tcp_offset (a new frame named
    "clothbt_tcp"). Base velocity limits for the whole-body IK are (linear, linear, angular)
    as a world-frame box: the IK does not model the lateral (non-holonomic) limit, so keep
    `use_base` off for a wheeled base with lateral 0.
    """
    base, arm = robot.base, robot.arm
    mount_in_root = _mount_link_in_root(str(base.urdf), base.root_link, arm.mount_link)
    arm_root_in_mount = pin.SE3(
        pin.rpy.rpyToMatrix(*arm.mount_pose.rpy), np.asarray(arm.mount_pose.xyz, dtype=float)
    )
    arm_root_in_base = mount_in_root * arm_root_in_mount
    limits = base.max_velocity
    return MobileManipulatorDescription(
        arm_urdf=Path(arm.urdf),
        arm_joint_names=tuple(arm.joints),
        arm_mount_xyz=_vec3(arm_root_in_base.translation),
        arm_mount_rpy=_vec3(pin.rpy.matrixToRpy(arm_root_in_base.rotation)),
        base_height=float(base.standing_height),
        tcp_frame=TCP_FRAME_NAME,
        tcp_parent_link=arm.tcp_frame,
        tcp_offset_xyz=tuple(arm.tcp_offset.xyz),
        tcp_offset_rpy=tuple(arm.tcp_offset.rpy),
        base_velocity_limits=(limits.linear, limits.linear, limits.angular),
        arm_velocity_limits=tuple(arm.max_joint_velocity),
        name=robot.name,
    )
