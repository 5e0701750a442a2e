"""The configuration that gives one process its DDS Security identity and
permissions, for either vendor, from a folder made by launch/security/make-pki."""
import os


def cyclone_security(pki, name):
    def f(x):
        return "file:" + os.path.join(pki, x)
    return ('<CycloneDDS xmlns="https://cdds.io/config"><Domain Id="any"><Security>'
            '<Authentication><Library path="dds_security_auth" initFunction="init_authentication" '
            'finalizeFunction="finalize_authentication"/>'
            f'<IdentityCA>{f("ca_cert.pem")}</IdentityCA><IdentityCertificate>{f(name + "_cert.pem")}'
            f'</IdentityCertificate><PrivateKey>{f(name + "_key.pem")}</PrivateKey></Authentication>'
            '<AccessControl><Library path="dds_security_ac" initFunction="init_access_control" '
            'finalizeFunction="finalize_access_control"/>'
            f'<PermissionsCA>{f("ca_cert.pem")}</PermissionsCA><Governance>{f("governance.p7s")}</Governance>'
            f'<Permissions>{f(name + "_permissions.p7s")}</Permissions></AccessControl>'
            '<Cryptographic><Library path="dds_security_crypto" initFunction="init_crypto" '
            'finalizeFunction="finalize_crypto"/></Cryptographic>'
            '</Security></Domain></CycloneDDS>\n')


def write_fragment(pki, name):
    """Writes PKI/<name>_cyclone.xml and returns its path."""
    path = os.path.join(pki, f"{name}_cyclone.xml")
    with open(path, "w") as out:
        out.write(cyclone_security(pki, name))
    return path


def fastdds_profile(pki, name, loopback_profile):
    """A Fast DDS profile file: the loopback profile plus the process's DDS Security
    properties (PKI-DH, Access-Permissions, AES-GCM-GMAC). Returns its path."""
    def f(x):
        return "file://" + os.path.join(pki, x)  # Fast DDS takes file:// URIs only
    props = {
        "dds.sec.auth.plugin": "builtin.PKI-DH",
        "dds.sec.auth.builtin.PKI-DH.identity_ca": f("ca_cert.pem"),
        "dds.sec.auth.builtin.PKI-DH.identity_certificate": f(name + "_cert.pem"),
        "dds.sec.auth.builtin.PKI-DH.private_key": f(name + "_key.pem"),
        "dds.sec.access.plugin": "builtin.Access-Permissions",
        "dds.sec.access.builtin.Access-Permissions.permissions_ca": f("ca_cert.pem"),
        "dds.sec.access.builtin.Access-Permissions.governance": f("governance.p7s"),
        "dds.sec.access.builtin.Access-Permissions.permissions": f(name + "_permissions.p7s"),
        "dds.sec.crypto.plugin": "builtin.AES-GCM-GMAC",
    }
    policy = "<propertiesPolicy><properties>" + "".join(
        f"<property><name>{k}</name><value>{v}</value></property>" for k, v in props.items()) + \
        "</properties></propertiesPolicy>"
    with open(loopback_profile) as src:
        text = src.read()
    assert "</rtps>" in text, loopback_profile
    path = os.path.join(pki, f"{name}_fastdds.xml")
    with open(path, "w") as out:
        out.write(text.replace("</rtps>", policy + "</rtps>", 1))
    return path
